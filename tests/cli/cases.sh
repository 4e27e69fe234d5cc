#!/usr/bin/env bash
# The CLI's behaviour on good input, one CTest test per case.
# Usage: cases.sh PERPGYRO SOURCE_DIR CASE
set -euo pipefail
bin=$1 src=$2 name=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

fail() { echo "FAIL: $*" >&2; exit 1; }
expect_eq() { [ "$1" = "$2" ] || fail "$3: got '$1', expected '$2'"; }
wide_header="Omega,omega_1,omega_2,omega_3,omega_4,omega_5,omega_6,status"

case_header_rows() {  # the paper's default sweep: 0..1600 rad/s in steps of 1
  "$bin" sweep > out.csv 2> err.txt
  expect_eq "$(head -n 1 out.csv)" "$wide_header" "header"
  expect_eq "$(wc -l < out.csv)" 1602 "line count"
  expect_eq "$(sed -n 2p out.csv | cut -d, -f1)" 0 "first Omega"
  expect_eq "$(tail -n 1 out.csv | cut -d, -f1)" 1600 "last Omega"
  expect_eq "$(tail -n +2 out.csv | cut -d, -f8 | sort -u)" ok "statuses"
  [ ! -s err.txt ] || fail "stderr not empty: $(cat err.txt)"
}

case_decimal_step() {  # omax is included when it lies on the grid, even for a decimal step
  "$bin" sweep --omin 0 --omax 1 --step 0.1 > out.csv
  expect_eq "$(wc -l < out.csv)" 12 "line count"
  expect_eq "$(tail -n 1 out.csv | cut -d, -f1)" 1 "last Omega"
}

case_long_format() {  # six rows per Omega holding the same numbers as the wide layout
  "$bin" sweep --omax 100 --base log-plate > wide.csv
  "$bin" sweep --omax 100 --base log-plate --format long > long.csv
  expect_eq "$(head -n 1 long.csv)" "Omega,branch,omega,status" "header"
  expect_eq "$(wc -l < long.csv)" $((101 * 6 + 1)) "line count"
  awk -F, 'NR > 1 && $2 != (NR - 2) % 6 + 1 { exit 1 }' long.csv || fail "branch column"
  # Rebuild the wide layout from the long one (wide status = the worst; here all are ok).
  awk -F, 'NR == 1 { next } { row = row (row == "" ? $1 : "") "," $3 }
           $2 == 6 { print row ",ok"; row = "" }' long.csv > rebuilt.csv
  tail -n +2 wide.csv | cmp -s - rebuilt.csv || fail "long values differ from wide values"
}

case_output_file() {  # -o writes the same bytes as stdout, replaces the old file, leaves no temp
  "$bin" sweep --omax 50 > stdout.csv
  printf 'old contents\n' > out.csv
  chmod 640 out.csv
  "$bin" sweep --omax 50 -o out.csv > stdout2.txt
  cmp -s stdout.csv out.csv || fail "-o output differs from stdout output"
  [ ! -s stdout2.txt ] || fail "stdout not empty with -o"
  expect_eq "$(stat -c %a out.csv)" 640 "mode of the replaced file"
  expect_eq "$(ls -A | tr '\n' ' ')" "out.csv stdout.csv stdout2.txt " "directory contents"
  "$bin" sweep --omax 50 -o - | cmp -s stdout.csv - || fail "-o - is not stdout"
}

case_config_precedence() {  # config values replace defaults; the command line wins over both
  "$bin" params --config "$src/tests/cli/data/override.ini" --L 0.7 > p.ini
  grep -q '^L = 0.7 ' p.ini || fail "command line --L 0.7 did not win"
  grep -q '^H = 2 ' p.ini || fail "H = 2 from the config file not used"
  grep -q '^ax = 0.02 ' p.ini || fail "default ax not kept"
  "$bin" sweep --config "$src/tests/cli/data/override.ini" --L 0.7 --omax 40 > a.csv
  "$bin" sweep --H 2 --L 0.7 --omax 40 > b.csv
  cmp -s a.csv b.csv || fail "config + flag sweep differs from the flags-only sweep"
}

case_table1() {  # data/table1.ini is the paper's Table 1, i.e. the defaults
  "$bin" params --config "$src/data/table1.ini" > t.ini
  "$bin" params > d.ini
  cmp -s t.ini d.ini || fail "table1.ini parameters differ from the defaults"
  "$bin" sweep --config "$src/data/table1.ini" --omax 200 > a.csv
  "$bin" sweep --omax 200 > b.csv
  cmp -s a.csv b.csv || fail "sweep with table1.ini differs from the default sweep"
}

case_params_roundtrip() {  # params prints what --config reads back to the same computation
  local opts=(--base circular-plate --L 0.1 --Iz 1.5 --nu 0.25 --omin -20 --omax 50 --step 0.25)
  "$bin" params "${opts[@]}" > p.ini
  "$bin" params --config p.ini > q.ini
  cmp -s p.ini q.ini || fail "params --config of its own output differs"
  "$bin" sweep --config p.ini > a.csv
  "$bin" sweep "${opts[@]}" > b.csv
  cmp -s a.csv b.csv || fail "sweep from the params file differs"
  grep -q '^# Iz = ' <("$bin" params) || fail "unset Iz not written as a comment"
}

case_threads() {  # results do not depend on the thread count
  "$bin" sweep --omax 3000 --threads 1 > a.csv
  "$bin" sweep --omax 3000 --threads 3 > b.csv
  "$bin" sweep --omax 3000 --threads 0 --quiet > c.csv
  cmp -s a.csv b.csv && cmp -s a.csv c.csv || fail "output depends on --threads"
}

svg_check() {  # FILE PATHS TITLE: well-formed XML, PATHS branch <path>s, the title
  python3 - "$@" <<'PY' || fail "SVG check failed for $1"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = doc.getElementsByTagName("path")
assert len(paths) == int(sys.argv[2]), f"{len(paths)} paths"
assert all(p.getAttribute("class") == "branch" and p.getAttribute("d") for p in paths)
assert len({p.getAttribute("stroke") for p in paths}) == len(paths), "colours repeat"
title = doc.getElementsByTagName("title")[0].firstChild.data
assert title == sys.argv[3], title
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ["gyricity \u03a9 [rad/s]", "eigenfrequency \u03c9 [rad/s]", "branch 1",
              f"branch {len(paths)}",
              "0", "1500"]:
    assert label in texts, label
assert sum(t.replace(".", "").isdigit() for t in texts) >= 8, "too few tick labels"
PY
}

case_svg() {  # the Campbell diagram: well-formed, one <path> per branch, labelled
  "$bin" sweep --plot p.svg -o /dev/null
  svg_check p.svg 6 "Perpendicular gyroscope, clamped base, L = 0.5 m"
  "$bin" sweep --base circular-plate --L 0.1 --plot q.svg > /dev/null
  svg_check q.svg 6 "Perpendicular gyroscope, circular-plate base, L = 0.1 m"
  expect_eq "$(ls -A | tr '\n' ' ')" "p.svg q.svg " "directory contents"
}

case_help_version() {  # --help and --version exit 0; sweep --help lists every option and unit
  "$bin" --help | grep -q '^Usage: perpgyro' || fail "--help"
  "$bin" --version | grep -Eq '^perpgyro [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version"
  "$bin" params --help | grep -q -- '--config' || fail "params --help"
  "$bin" compare --help | grep -q -- '--plot' || fail "compare --help"
  "$bin" --help | grep -q -- 'compare' || fail "--help lacks compare"
  "$bin" sweep --help > help.txt
  for o in model base omin omax step H ax Ex Gx L az Ez Gz m I0 I1 Iz R thickness Ep nu \
           config output format plot threads quiet help; do
    grep -q -- "--$o " help.txt || fail "sweep --help lacks --$o"
  done
  for u in "[m]" "[Pa]" "[kg]" "[kg m^2]" "[rad/s]" "(=1600)" "(=7e+10)" "(=0.3)"; do
    grep -qF -- "$u" help.txt || fail "sweep --help lacks $u"
  done
}

case_incomplete() {  # an Omega the solver cannot handle: status column, stderr, exit 3
  local rc=0
  "$bin" sweep --omin 1e200 --omax 1e200 -o out.csv 2> err.txt || rc=$?
  expect_eq "$rc" 3 "exit code"
  expect_eq "$(tail -n 1 out.csv | cut -d, -f8)" failed "status column"
  grep -q 'sweep incomplete' err.txt || fail "no 'sweep incomplete' on stderr"
}

case_model_parallel() {  # five branches; the Omega = 0 row holds the double roots
  "$bin" sweep --model parallel > out.csv 2> err.txt
  expect_eq "$(head -n 1 out.csv)" "Omega,omega_1,omega_2,omega_3,omega_4,omega_5,status" "header"
  expect_eq "$(wc -l < out.csv)" 1602 "line count"
  expect_eq "$(sed -n 2p out.csv | cut -d, -f7)" multiple "status at Omega = 0"
  expect_eq "$(tail -n +3 out.csv | cut -d, -f7 | sort -u)" ok "statuses for Omega > 0"
  sed -n 2p out.csv | awk -F, '$2 != $3 || $4 != $5 { exit 1 }' || fail "Omega = 0 pairs differ"
  grep -q '^note: 1 Omega points carry a multiple' err.txt || fail "no note on the double roots"
  "$bin" sweep --model parallel --base log-plate --plot p.svg -o /dev/null
  svg_check p.svg 5 "Parallel gyroscope, log-plate base"
}

case_model_ex_ctbc() {  # the same branches as the two-beam model, to 1e-10
  "$bin" sweep --model ex-ctbc --base circular-plate --L 0.1 --omax 800 --step 2 > ex.csv
  "$bin" sweep --base circular-plate --L 0.1 --omax 800 --step 2 > two.csv
  expect_eq "$(head -n 1 ex.csv)" "$wide_header" "header"
  expect_eq "$(wc -l < ex.csv)" 402 "line count"
  paste -d, ex.csv two.csv | awk -F, 'NR > 1 { for (k = 2; k <= 7; ++k) {
      d = $k / $(k + 8) - 1; if (d < 0) d = -d; if (d > 1e-10) exit 1 } }' ||
    fail "ex-ctbc branches differ from the perpendicular ones"
  "$bin" sweep --model ex-ctbc --plot p.svg -o /dev/null
  svg_check p.svg 6 "Ex-CTBC model, clamped base, L = 0.5 m"
}

compare_header="Omega,perpendicular_omega_1,perpendicular_omega_2,perpendicular_omega_3"
compare_header+=",perpendicular_omega_4,perpendicular_omega_5,perpendicular_omega_6"
compare_header+=",parallel_omega_1,parallel_omega_2,parallel_omega_3,parallel_omega_4"
compare_header+=",parallel_omega_5,perpendicular_status,parallel_status"

case_compare_csv() {  # one table holding exactly the two models' own sweeps
  local opts=(--base log-plate --L 0.1 --omax 300 --step 0.5)
  "$bin" compare "${opts[@]}" > c.csv 2> err.txt
  expect_eq "$(head -n 1 c.csv)" "$compare_header" "header"
  expect_eq "$(wc -l < c.csv)" 602 "line count"
  "$bin" sweep "${opts[@]}" > perp.csv
  "$bin" sweep --model parallel "${opts[@]}" > par.csv
  cut -d, -f1-7,13 c.csv | tail -n +2 | cmp -s - <(tail -n +2 perp.csv) ||
    fail "perpendicular columns differ from sweep"
  cut -d, -f1,8-12,14 c.csv | tail -n +2 | cmp -s - <(tail -n +2 par.csv) ||
    fail "parallel columns differ from sweep --model parallel"
  "$bin" compare "${opts[@]}" --format long -o long.csv
  expect_eq "$(head -n 1 long.csv)" "Omega,model,branch,omega,status" "long header"
  expect_eq "$(wc -l < long.csv)" $((601 * 11 + 1)) "long line count"
  expect_eq "$(cut -d, -f2 long.csv | tail -n +2 | sort | uniq -c | awk '{print $1}' | tr '\n' ' ')" \
    "3005 3606 " "rows per model"
}

case_compare_svg() {  # both families in one plot: 6 dashed paths, 5 solid
  "$bin" compare --L 0.1 --plot c.svg -o /dev/null
  python3 - c.svg <<'PY' || fail "compare SVG check failed"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = doc.getElementsByTagName("path")
assert len(paths) == 11, f"{len(paths)} paths"
assert all(p.getAttribute("class") == "branch" and p.getAttribute("d") for p in paths)
dashed = [p for p in paths if p.getAttribute("stroke-dasharray")]
assert len(dashed) == 6, f"{len(dashed)} dashed paths"
assert len({p.getAttribute("stroke") for p in dashed}) == 1
assert len({p.getAttribute("stroke") for p in paths}) == 2, "one colour per model"
title = doc.getElementsByTagName("title")[0].firstChild.data
assert title == "Perpendicular (dashed, L = 0.1 m) and parallel (solid) gyroscopes, clamped base", title
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ["perpendicular", "parallel", "gyricity \u03a9 [rad/s]"]:
    assert label in texts, label
legend = [l for l in doc.getElementsByTagName("line") if l.getAttribute("stroke-width") == "2.5"]
assert [bool(l.getAttribute("stroke-dasharray")) for l in legend] == [True, False], "legend"
PY
}

case_modes_csv() {  # one row per branch; the whirl of precession and nutation (docs/model.md)
  "$bin" modes --Omega 1600 > m.csv
  expect_eq "$(head -n 1 m.csv | cut -d, -f1-5)" "branch,omega,whirl,ellipticity,residual" "header"
  expect_eq "$(wc -l < m.csv)" 7 "line count"
  expect_eq "$(sed -n 2p m.csv | cut -d, -f3)" backward "precession whirl"
  expect_eq "$(sed -n 7p m.csv | cut -d, -f3)" forward "nutation whirl"
  expect_eq "$("$bin" modes --Omega 0 | tail -n +2 | cut -d, -f3 | sort -u)" linear "Omega = 0"
  "$bin" modes --Omega -1600 --branch 6 > n.csv
  expect_eq "$(wc -l < n.csv)" 2 "one branch"
  expect_eq "$(sed -n 2p n.csv | cut -d, -f3)" forward "reversed spin, same label"
  expect_eq "$(sed -n 2p n.csv | cut -d, -f7)" -1 "reversed spin, reversed sense"
  "$bin" modes --Omega 400 --plot m.svg > /dev/null
  grep -q "<svg" m.svg || fail "no SVG"
}

case_plate_outputs() {  # the polar-grid CSV and the SVG, written atomically
  "$bin" plate --base circular-plate --Omega 400 --branch 3 --frames 6 --plot c.svg -o f.csv
  expect_eq "$(head -n 1 f.csv)" "r,theta,y,z,u_re,u_im" "header"
  expect_eq "$(wc -l < f.csv)" $((41 * 72 + 1)) "line count"
  # clamped edge: zero deflection on the last ring
  awk -F, 'NR > 1 && $1 == 1 && ($5 > 1e-12 || $5 < -1e-12) { exit 1 }' f.csv || fail "edge"
  grep -q "<svg" c.svg || fail "no SVG"
}

"case_$name"
