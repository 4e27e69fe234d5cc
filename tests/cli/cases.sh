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
# BRANCHES: the --sensitivity columns of sd.csv (one Omega) against the branches' slope from
# sw.csv (Omega -+ 0.1) and the rho-x difference of r0.csv and r1.csv (rho-x -+ 1); the roots'
# 1e-12 and the steps' truncation set the tolerances
mass_sensitivities() {
  python3 - "$1" sd.csv sw.csv r0.csv r1.csv <<'PY'
import csv, sys
branches = int(sys.argv[1])
d, w, r0, r1 = (list(csv.DictReader(open(f))) for f in sys.argv[2:])
for k in range(1, branches + 1):
    wk = float(d[0][f"omega_{k}"])
    slope = (float(w[1][f"omega_{k}"]) - float(w[0][f"omega_{k}"])) / 0.2
    got = float(d[0][f"domega_{k}_dOmega"])
    assert abs(got - slope) <= 1e-4 * abs(slope) + 1e-8 * wk, (k, got, slope)
    drho = (float(r1[0][f"omega_{k}"]) - float(r0[0][f"omega_{k}"])) / 2
    got = float(d[0][f"domega_{k}_drho-x"])
    assert abs(got - drho) <= 1e-5 * abs(drho) + 1e-9 * wk, (k, got, drho)
PY
}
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
  # many chunks, a last one cut short, every way of writing rows: the same bytes on 1, 2 and 5
  for run in "sweep --step 0.01 --omax 523.45" "sweep --step 0.1 --omax 777.7 --format long" \
             "sweep --step 0.5 --omax 1234 --sensitivity L,thickness --base circular-plate" \
             "sweep --step 0.5 --omax 1600 --whirl" "compare --step 0.25 --omax 1100" \
             "compare --bases clamped,log-plate --step 0.25 --omax 900" \
             "map --vary L --from 0.2 --to 0.6 --count 3 --step 0.5 --omax 1300"; do
    # shellcheck disable=SC2086
    for t in 1 2 5; do "$bin" $run -q --threads $t > t$t.csv; done
    cmp -s t1.csv t2.csv && cmp -s t1.csv t5.csv || fail "$run: output depends on --threads"
  done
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

plot_axes() {  # SVG CSV COLUMNS... : the y ticks contain the columns' values over the grid
  python3 - "$@" <<'PY'
import csv, sys, xml.dom.minidom
svg, table, cols = sys.argv[1], sys.argv[2], sys.argv[3:]
doc = xml.dom.minidom.parse(svg)
ticks = sorted(float(t.firstChild.data) for t in doc.getElementsByTagName("text")
               if t.getAttribute("text-anchor") == "end" and t.firstChild)
rows = list(csv.DictReader(open(table)))
vals = [float(r[c]) for r in rows for c in cols]
lo, hi = min(vals), max(vals)
assert ticks[0] <= lo and ticks[-1] >= hi, (ticks, lo, hi)
step = ticks[1] - ticks[0]
print(ticks[0], ticks[-1], step, lo, hi)
PY
}

svg_texts() {  # SVG: every text element's content, one per line
  python3 -c 'import sys, xml.dom.minidom
for t in xml.dom.minidom.parse(sys.argv[1]).getElementsByTagName("text"):
    print(t.firstChild.data if t.firstChild else "")' "$1"
}

svg_paths() {  # SVG: how many branch paths
  python3 -c 'import sys, xml.dom.minidom
print(sum(p.getAttribute("class") == "branch"
          for p in xml.dom.minidom.parse(sys.argv[1]).getElementsByTagName("path")))' "$1"
}

render() {  # SVG: renders, when rsvg-convert is there
  if command -v rsvg-convert > /dev/null; then
    rsvg-convert "$1" -o "$1.png" || fail "$1 does not render"
  fi
}

case_plot_style() {  # --omega-range, --show-branches, --title, --legend
  local r
  # fitted to the branches drawn: from 0, ending on the first tick above the data
  "$bin" sweep --omax 150 --show-branches 1-3 -o a.csv --plot a.svg
  r=$(plot_axes a.svg a.csv omega_1 omega_2 omega_3) || fail "a.svg: axis misses the data"
  read -r lo top step _ hi <<< "$r"
  expect_eq "$lo" 0.0 "a.svg: lowest tick"
  python3 -c "import sys; sys.exit(not ($top - $step < $hi <= $top))" ||
    fail "a.svg: axis not fitted ($r)"
  expect_eq "$(svg_paths a.svg)" 3 "a.svg: branches drawn"
  svg_texts a.svg > a.txt  # (files, not pipes into grep -q: its early exit fails the pipeline)
  grep -qx 'branch 3' a.txt || fail "a.svg: no legend entry for branch 3"
  ! grep -qx 'branch 4' a.txt || fail "a.svg: branch 4 in the legend"
  render a.svg
  # the paper's figure 3 inset: branches 2 and 3 near Omega = 53 rad/s, where their gap is
  # 1.8 rad/s; the axis is fitted away from 0
  "$bin" sweep --omin 40 --omax 60 --step 0.01 --show-branches 2,3 -o z.csv --plot z.svg -q
  r=$(plot_axes z.svg z.csv omega_2 omega_3) || fail "z.svg: axis misses the data"
  read -r lo top step _ hi <<< "$r"
  python3 -c "import sys; sys.exit(not ($lo > 0 and $top - $lo <= 12))" ||
    fail "z.svg: the zoom is not fitted ($r)"
  python3 -c "import csv, sys
g = min(float(r['omega_3']) - float(r['omega_2']) for r in csv.DictReader(open('z.csv')))
sys.exit(not 1.75 < g < 1.85)" || fail "z.csv: the 2-3 gap is not 1.8 rad/s"
  render z.svg
  # a given range, a title, labels
  "$bin" sweep --show-branches 2,3 --omega-range 100:300 --title "Two branches" \
    --legend second,third -o /dev/null --plot b.svg
  svg_texts b.svg > b.txt
  grep -qx 100 b.txt && grep -qx 300 b.txt || fail "b.svg: range"
  ! grep -qx 50 b.txt || fail "b.svg: a tick below the range"
  expect_eq "$(python3 -c 'import sys, xml.dom.minidom
print(xml.dom.minidom.parse(sys.argv[1]).getElementsByTagName("title")[0].firstChild.data)' \
    b.svg)" "Two branches" "b.svg: title"
  grep -qx second b.txt && grep -qx third b.txt ||
    fail "b.svg: labels"
  ! grep -q '^branch' b.txt || fail "b.svg: default labels remain"
  render b.svg
  "$bin" sweep --legend none -o /dev/null --plot c.svg
  svg_texts c.svg > c.txt
  ! grep -q '^branch' c.txt || fail "c.svg: --legend none draws a legend"
  expect_eq "$(svg_paths c.svg)" 6 "c.svg: branches drawn"
  # compare: the parallel model's axial branch (about 9400 rad/s) left out
  "$bin" compare --show-branches 1-4 -o d.csv --plot d.svg -q
  expect_eq "$(svg_paths d.svg)" 8 "d.svg: branches drawn"
  r=$(plot_axes d.svg d.csv perpendicular_omega_1 perpendicular_omega_4 parallel_omega_4) ||
    fail "d.svg: axis misses the data"
  read -r lo top step _ hi <<< "$r"
  python3 -c "import sys; sys.exit(not $top <= 1000)" || fail "d.svg: axis not fitted ($r)"
  render d.svg
  # a long title widens the canvas to its drawn width at 16 units: in DejaVu Sans, the widest
  # font a renderer falls back to, "Long title " averages 0.457 em a character and digits 0.636
  local long digits
  long=$(printf 'Long title %.0s' $(seq 12))
  digits=$(printf '0123456789%.0s' $(seq 10))
  for t in "$long:0.457" "$digits:0.636"; do
    "$bin" sweep --omax 10 --title "${t%:*}" -o /dev/null --plot e.svg
    python3 -c "import sys, xml.dom.minidom
w = float(xml.dom.minidom.parse('e.svg').documentElement.getAttribute('width'))
sys.exit(not w >= float(sys.argv[2]) * 16 * len(sys.argv[1]))" "${t%:*}" "${t##*:}" ||
      fail "e.svg: title wider than the canvas (${t##*:} em)"
  done
  # --title on the other plots
  "$bin" map --vary L --from 0.2 --to 0.4 --count 2 --omax 20 --title "A map" -o /dev/null \
    --plot f.svg
  grep -q '<title>A map</title>' f.svg || fail "map --title"
  "$bin" modes --Omega 10 --title "Some modes" -o /dev/null --plot g.svg
  grep -q '<title>Some modes</title>' g.svg || fail "modes --title"
  # one map value: the axis stays around it (a positive length keeps a positive axis)
  "$bin" map --vary L --from 0.3 --to 0.3 --count 1 --omax 100 -q -o /dev/null --plot h.svg
  python3 -c "import sys, xml.dom.minidom
t = [float(e.firstChild.data) for e in xml.dom.minidom.parse('h.svg').getElementsByTagName('text')
     if e.getAttribute('text-anchor') == 'end' and e.firstChild]
sys.exit(not (t and min(t) > 0 and min(t) <= 0.3 <= max(t)))" || fail "h.svg: map axis for one value"
  # one mode's panel: the title and the key fit the canvas (0.6 em per character at least)
  "$bin" modes --Omega 100 --branch 3 -o /dev/null --plot k.svg
  python3 -c "import sys, xml.dom.minidom
d = xml.dom.minidom.parse('k.svg')
w = float(d.documentElement.getAttribute('width'))
title = d.getElementsByTagName('title')[0].firstChild.data
key = [e.firstChild.data for e in d.getElementsByTagName('text')
       if e.getAttribute('font-size') == '11' and e.firstChild]
assert key, 'no key'
sys.exit(not (w >= 0.6 * 15 * len(title) and all(w >= 12 + 0.6 * 11 * len(k) for k in key)))" ||
    fail "k.svg: the title or the key is wider than the canvas"
  render h.svg
  render k.svg
}

case_progress() {  # a bar with rate and ETA on a terminal only (script(1) gives one), not with -q
  # no pseudo-terminal to be had (a container without /dev/pts): skipped, CTest says so
  script -qec true /dev/null > /dev/null 2>&1 || { echo "no pseudo-terminal: skipped" >&2; exit 77; }
  # 5e6 points on one thread: a few seconds even on a fast machine, past the bar's first second
  local long=(--step 0.0003 --omax 1500 --threads 1 -o /dev/null)
  script -qec "$(printf '%q ' "$bin" sweep "${long[@]}")" tty.txt > /dev/null
  tr '\r' '\n' < tty.txt > bar.txt
  grep -Eq '^\[[#.]{40}\] +[0-9]+% of 5000001 points, [0-9.e+]+ points/s, ETA [0-9]+ (s|min)' \
    bar.txt || fail "sweep: no progress bar with rate and ETA: $(tail -c 300 bar.txt)"
  script -qec "$(printf '%q ' "$bin" map --vary L --from 0.2 --to 0.6 --count 2 --step 0.0006 \
    --omax 1500 --threads 1 -o /dev/null)" tty.txt > /dev/null
  tr '\r' '\n' < tty.txt > bar.txt
  grep -Eq 'of 5000002 points, .* points/s, ETA' bar.txt ||
    fail "map: no progress bar over every value: $(tail -c 300 bar.txt)"
  # critical: 99 941 orders (the most it takes), about two seconds on a fast machine
  script -qec "$(printf '%q ' "$bin" critical --orders 0.6:1000:0.01 -o /dev/null)" tty.txt > /dev/null
  tr '\r' '\n' < tty.txt > bar.txt
  grep -Eq 'of 99941 orders, [0-9.e+]+ orders/s, ETA' bar.txt ||
    fail "critical: no progress bar over the orders: $(tail -c 300 bar.txt)"
  script -qec "$(printf '%q ' "$bin" sweep "${long[@]}" -q)" tty.txt > /dev/null
  ! grep -q 'points/s' tty.txt || fail "sweep -q drew a progress bar"
  "$bin" sweep "${long[@]}" 2> err.txt
  [ ! -s err.txt ] || fail "a progress bar on a stderr that is not a terminal"
}

case_help_width() {  # --help fills $COLUMNS or the terminal's width (60 to 100), losing nothing
  local cmds=("" sweep compare map critical asymptotes modes plate params) c w
  # the options each help names, at the default width (no terminal here: 100)
  for c in "${cmds[@]}"; do env -u COLUMNS "$bin" $c --help > "d_$c.txt"; done
  for w in 60 67 80; do
    for c in "${cmds[@]}"; do
      COLUMNS=$w "$bin" $c --help > "w_$c.txt"
      awk -v w=$w 'length > w { print w ": " $0; bad = 1 } END { exit bad }' "w_$c.txt" ||
        fail "'$c --help' at COLUMNS=$w has lines over $w columns"
      ! grep -n ' $' "w_$c.txt" || fail "'$c --help' at COLUMNS=$w: trailing spaces"
      cmp -s <(grep -o -- '--[a-z][a-z-]*' "d_$c.txt" | sort -u) \
             <(grep -o -- '--[a-z][a-z-]*' "w_$c.txt" | sort -u) ||
        fail "'$c --help' at COLUMNS=$w names other options than at 100"
      # every word of the description survives the filling (Boost may split a long one)
      [ "$(tr -s ' \n' '\n\n' < "w_$c.txt" | grep -c .)" -ge \
        "$(tr -s ' \n' '\n\n' < "d_$c.txt" | grep -c .)" ] || fail "'$c --help' at $w lost words"
    done
  done
  # wider than 100, unreadable or too narrow: clamped to 100 and 60
  for w in 200 abc ""; do
    COLUMNS=$w "$bin" sweep --help | cmp -s - d_sweep.txt || fail "COLUMNS='$w' is not width 100"
  done
  COLUMNS=20 "$bin" sweep --help > n.txt
  awk 'length > 60 { bad = 1 } END { exit bad }' n.txt &&
    cmp -s n.txt <(COLUMNS=60 "$bin" sweep --help) || fail "COLUMNS=20 is not width 60"
  # the terminal's own width, without $COLUMNS (script(1) gives a terminal; none: not checked)
  if script -qec true /dev/null > /dev/null 2>&1; then
    env -u COLUMNS script -qec "stty cols 72; $(printf '%q ' "$bin") sweep --help" tty.txt \
      > /dev/null
    tr -d '\r' < tty.txt | grep -Ev '^Script (started|done) ' > t.txt  # script's own lines
    grep -q -- '--omega-range' t.txt || fail "no help on the terminal: $(head -c 200 t.txt)"
    awk 'length > 72 { bad = 1 } END { exit bad }' t.txt ||
      fail "help wider than a 72-column terminal"
    cmp -s t.txt d_sweep.txt && fail "help on a 72-column terminal is the 100-column one"
  fi
  return 0
}

case_help_version() {  # --help and --version exit 0; sweep --help lists every option and unit
  # into files: a `| grep -q` that exits early would end the writer by SIGPIPE (pipefail)
  "$bin" --help > top.txt
  grep -q '^Usage: perpgyro' top.txt || fail "--help"
  "$bin" --version | grep -Eq '^perpgyro [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version"
  "$bin" params --help > params.txt
  grep -q -- '--config' params.txt || fail "params --help"
  "$bin" compare --help > compare.txt
  grep -q -- '--plot' compare.txt || fail "compare --help"
  grep -q -- 'compare' top.txt || fail "--help lacks compare"
  "$bin" sweep --help > help.txt
  # every help text: no trailing space, no line over 100 columns
  for c in sweep compare map critical asymptotes modes plate params; do
    "$bin" $c --help > "h_$c.txt"
  done
  ! grep -n ' $' top.txt h_*.txt || fail "trailing spaces in --help"
  # one exit-status paragraph per command, its own (params has none)
  for c in sweep compare map critical asymptotes modes plate; do
    expect_eq "$(grep -c '^Exit status:' "h_$c.txt")" 1 "exit-status paragraphs in '$c --help'"
  done
  grep -q 'sweep incomplete' h_critical.txt && fail "critical --help: the sweep's exit status"
  awk 'length > 100 { print FILENAME ": " $0; bad = 1 } END { exit bad }' top.txt h_*.txt ||
    fail "--help lines over 100 columns"
  for o in model base omin omax step H ax Ex Gx L az Ez Gz m I0 I1 Iz R thickness Ep nu \
           config output format plot omega-range show-branches title legend threads quiet help; do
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

case_square_plate() {  # the issue's run, the params springs, and --side = --side-y + --side-z
  "$bin" sweep --base square-plate --side 2 --L 0.1 --omax 200 --step 10 > sq.csv 2> err.txt
  expect_eq "$(head -n 1 sq.csv)" "$wide_header" "header"
  expect_eq "$(wc -l < sq.csv)" 22 "line count"
  expect_eq "$(tail -n +2 sq.csv | cut -d, -f8 | sort -u)" ok "statuses"
  [ ! -s err.txt ] || fail "stderr not empty: $(cat err.txt)"
  # the default side is 2R, and a 2 x 2 rectangle is the same plate (to the solver's accuracy)
  "$bin" sweep --base square-plate --L 0.1 --omax 200 --step 10 | cmp -s - sq.csv ||
    fail "default side is not 2R"
  "$bin" sweep --base rectangular-plate --side-y 2 --side-z 2 --L 0.1 --omax 200 --step 10 \
    > rect.csv
  paste -d, sq.csv rect.csv | awk -F, 'NR > 1 { for (k = 2; k <= 7; ++k) {
      d = $k / $(k + 8) - 1; if (d < 0) d = -d; if (d > 1e-9) exit 1 } }' ||
    fail "2 x 2 rectangle differs from the square"
  # params: springs as comments, and the INI reads back to the same sweep
  "$bin" params --base rectangular-plate --side-y 2 --side-z 1 > p.ini
  grep -q '^side-y = 2 ' p.ini || fail "side-y not in the INI"
  grep -q '^side-z = 1 ' p.ini || fail "side-z not in the INI"
  grep -q '^#   k_u = .* N/m (estimated error ' p.ini || fail "k_u line"
  grep -q '^#   k_tilt_y = .* N m/rad (estimated error ' p.ini || fail "k_tilt_y line"
  grep -q '^#   status: ok' p.ini || fail "status line"
  ky=$(sed -n 's/^#   k_tilt_y = \([^ ]*\).*/\1/p' p.ini)
  kz=$(sed -n 's/^#   k_tilt_z = \([^ ]*\).*/\1/p' p.ini)
  awk -v y="$ky" -v z="$kz" 'BEGIN { exit !(y > 1.05 * z) }' ||
    fail "narrow in z: k_tilt_y ($ky) should exceed k_tilt_z ($kz)"
  "$bin" sweep --config p.ini --omax 50 --step 10 > a.csv
  "$bin" sweep --base rectangular-plate --side-y 2 --side-z 1 --omax 50 --step 10 > b.csv
  cmp -s a.csv b.csv || fail "params INI does not reproduce the sweep"
}

case_compare_bases() {  # one model on several bases: the columns are each base's own sweep
  local opts=(--L 0.5 --omax 100 --step 5)
  "$bin" compare --bases circular-plate,square-plate "${opts[@]}" --plot c.svg > c.csv
  header="Omega"
  for b in circular-plate square-plate; do
    for k in 1 2 3 4 5 6; do header+=",${b}_omega_$k"; done
  done
  header+=",circular-plate_status,square-plate_status"
  expect_eq "$(head -n 1 c.csv)" "$header" "header"
  "$bin" sweep --base circular-plate "${opts[@]}" > circ.csv
  "$bin" sweep --base square-plate "${opts[@]}" > sq.csv
  cut -d, -f1-7,14 c.csv | tail -n +2 | cmp -s - <(tail -n +2 circ.csv) ||
    fail "circular-plate columns differ from sweep"
  cut -d, -f1,8-13,15 c.csv | tail -n +2 | cmp -s - <(tail -n +2 sq.csv) ||
    fail "square-plate columns differ from sweep"
  python3 - c.svg <<'PY' || fail "compare --bases SVG check failed"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = doc.getElementsByTagName("path")
assert len(paths) == 12, f"{len(paths)} paths"
assert len({p.getAttribute("stroke") for p in paths}) == 2, "one colour per base"
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ["circular-plate", "square-plate (side 2 m)"]:
    assert label in texts, label
PY
  # the plate's outline in the legend and the title: runs with other sides are told apart
  "$bin" compare --bases clamped,rectangular-plate --side-y 2.5 --side-z 3 "${opts[@]}" \
    --plot d.svg > /dev/null
  python3 - d.svg <<'PY' || fail "compare --bases: the sides are not in the legend and title"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ["clamped", "rectangular-plate (2.5 m \u00d7 3 m)"]:
    assert label in texts, (label, texts)
title = doc.getElementsByTagName("title")[0].firstChild.data
assert title == ("Perpendicular gyroscope on clamped, rectangular-plate (2.5 m \u00d7 3 m), "
                 "L = 0.5 m"), title
PY
  "$bin" sweep --base square-plate --side 2.5 --omax 10 --plot s.svg > /dev/null
  grep -q "<title>Perpendicular gyroscope, square-plate base (side 2.5 m), L = 0.5 m</title>" \
    s.svg || fail "sweep's title: $(grep -o '<title>[^<]*' s.svg)"
  # an item's own parameters: its columns are the sweep with those parameters
  local eq=square-plate:side=1.7724538509055159
  "$bin" compare --bases "square-plate,$eq,clamped:L=0.1:m=2" "${opts[@]}" --plot e.svg > e.csv
  expect_eq "$(head -n 1 e.csv | cut -d, -f8,14,22)" \
    "${eq}_omega_1,clamped:L=0.1:m=2_omega_1,clamped:L=0.1:m=2_status" "header of changed items"
  "$bin" sweep --base square-plate --side 1.7724538509055159 "${opts[@]}" > sq2.csv
  "$bin" sweep --base clamped --L 0.1 --m 2 --omax 100 --step 5 > cl.csv
  cut -d, -f1-7,20 e.csv | tail -n +2 | cmp -s - <(tail -n +2 sq.csv) ||
    fail "the unchanged square-plate columns differ from sweep"
  cut -d, -f1,8-13,21 e.csv | tail -n +2 | cmp -s - <(tail -n +2 sq2.csv) ||
    fail "$eq columns differ from sweep --side 1.7724538509055159"
  cut -d, -f1,14-19,22 e.csv | tail -n +2 | cmp -s - <(tail -n +2 cl.csv) ||
    fail "clamped:L=0.1:m=2 columns differ from sweep --L 0.1 --m 2"
  python3 - e.svg <<'PY' || fail "compare --bases: the items' labels"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ["square-plate (side 2 m)", "square-plate (side 1.77245 m)",
              "clamped [L 0.1, m 2]"]:
    assert label in texts, (label, texts)
PY
}

case_critical_mass() {  # beams with mass: each crossing on the sweep's branch, and rho -> 0
  local rho=(--rho-x 2700 --rho-z 2700)
  "$bin" critical --orders 1,3 "${rho[@]}" --n-branches 8 > c.csv 2> err.txt
  expect_eq "$(head -n 1 c.csv)" "order,branch,Omega,omega,status" "header"
  expect_eq "$(tail -n +2 c.csv | cut -d, -f5 | sort -u)" ok "statuses"
  expect_eq "$(awk -F, '$1 == 1' c.csv | wc -l)" 8 "crossings of order 1"
  tail -n +2 c.csv | while IFS=, read -r k b O w st; do
    "$bin" sweep "${rho[@]}" --n-branches 8 --omin "$O" --omax "$O" --step 1 > s.csv
    awk -F, -v b="$b" -v w="$w" 'NR == 2 { d = ($(b + 1) - w) / w; if (d * d > 1e-22) exit 1 }' s.csv \
      || fail "order $k branch $b: the sweep with mass at Omega = $O gives $(sed -n 2p s.csv | cut -d, -f$((b + 1))), not $w"
  done
  # nearly massless beams: the massless crossings (the beams' own modes far above)
  "$bin" critical --orders 1 --rho-x 1e-6 --rho-z 1e-6 > m.csv
  "$bin" critical --orders 1 > z.csv
  paste -d, m.csv z.csv | tail -n +2 |
    awk -F, '{ d = ($3 - $8) / $8; if ($2 != $7 || d * d > 1e-16) bad = 1 } END { exit bad }' ||
    fail "critical with rho 1e-6 differs from the massless crossings beyond 1e-8"
}

case_critical() {  # every crossing lies on its branch: the sweep at that Omega agrees to 1e-12
  # a range FIRST:LAST:STEP is its decimals, listed
  "$bin" critical --orders 0.6:1.2:0.2,3 > r.csv
  "$bin" critical --orders 0.6,0.8,1,1.2,3 > l.csv
  cmp -s r.csv l.csv || fail "--orders 0.6:1.2:0.2,3 is not 0.6,0.8,1,1.2,3"
  "$bin" critical --orders 1,3 > c.csv 2> err.txt
  expect_eq "$(head -n 1 c.csv)" "order,branch,Omega,omega,status" "header"
  expect_eq "$(wc -l < c.csv)" 13 "line count (six crossings per order)"
  expect_eq "$(tail -n +2 c.csv | cut -d, -f5 | sort -u)" ok "statuses"
  [ ! -s err.txt ] || fail "stderr not empty: $(cat err.txt)"
  tail -n +2 c.csv | while IFS=, read -r k b O w st; do
    awk -F, -v k="$k" -v O="$O" -v w="$w" 'BEGIN { if (w != k * O && (w - k * O) ^ 2 > (1e-15 * w) ^ 2) exit 1 }' \
      || fail "omega != k Omega in row $k,$b"
    "$bin" sweep --omin "$O" --omax "$O" --step 1 > s.csv
    awk -F, -v b="$b" -v w="$w" 'NR == 2 { d = ($(b + 1) - w) / w; if (d * d > 1e-24) exit 1 }' s.csv \
      || fail "order $k branch $b: sweep at Omega = $O gives $(sed -n 2p s.csv | cut -d, -f$((b + 1))), not $w"
  done
}

case_critical_disc() {  # I1 > I0 at k = 1: the nutation branch has no crossing, and says why
  "$bin" critical --orders 1 --I1 6 > c.csv 2> err.txt
  expect_eq "$(wc -l < c.csv)" 6 "line count (five crossings)"
  expect_eq "$(tail -n +2 c.csv | cut -d, -f2 | tr '\n' ' ')" "1 2 3 4 5 " "branches"
  grep -q "branch 6 (nutation) never meets omega = 1 Omega: its slope tends to I1/I0 = 1.5 > 1" err.txt \
    || fail "no note on the missing branch: $(cat err.txt)"
  "$bin" critical --orders 1 --I1 6 --quiet > /dev/null 2> err.txt
  [ ! -s err.txt ] || fail "--quiet did not silence the note"
  "$bin" critical --orders 1 --model parallel -o p.csv
  expect_eq "$(wc -l < p.csv)" 6 "parallel: five crossings"
}

case_asymptotes() {  # one row per branch; the nutation slope is I1/I0
  "$bin" asymptotes -q > a.csv
  expect_eq "$(head -n 1 a.csv)" "branch,asymptote,coefficient,correction" "header"
  expect_eq "$(tail -n +2 a.csv | cut -d, -f2 | tr '\n' ' ')" \
    "precession locked locked locked locked nutation " "kinds"
  expect_eq "$(tail -n 1 a.csv | cut -d, -f3)" 0.5 "nutation slope"
  "$bin" asymptotes -q --model parallel > p.csv
  expect_eq "$(wc -l < p.csv)" 6 "parallel rows"
}

case_asymptotes_mass() {  # beams with mass: branches 1..N, then the nutation without a number
  local rho=(--rho-x 2700 --rho-z 2700)
  "$bin" asymptotes -q "${rho[@]}" > a.csv
  expect_eq "$(head -n 1 a.csv)" "branch,asymptote,coefficient,correction" "header"
  expect_eq "$(tail -n +2 a.csv | cut -d, -f1,2 | tr '\n' ' ')" \
    "1,precession 2,locked 3,locked 4,locked 5,locked 6,locked ,nutation " "rows"
  expect_eq "$(tail -n 1 a.csv)" ",nutation,0.5,nan" "nutation row"
  "$bin" asymptotes -q "${rho[@]}" --n-branches 3 > a3.csv
  head -n 4 a.csv | cmp -s - <(head -n 4 a3.csv) || fail "--n-branches 3: not the first rows"
  expect_eq "$(wc -l < a3.csv)" 5 "--n-branches 3 rows"
  "$bin" asymptotes -q "${rho[@]}" --units hz > hz.csv
  # against the solver at Omega = 1e5 (sweep), the massless tool as rho -> 0, and the units
  "$bin" sweep "${rho[@]}" --omin 1e5 --omax 1e5 --n-branches 4 > s.csv
  "$bin" asymptotes -q > m0.csv
  "$bin" asymptotes -q --rho-x 1e-6 --rho-z 1e-6 > m6.csv
  python3 - a.csv s.csv m0.csv m6.csv hz.csv <<'PY' || fail "asymptotes with mass"
import csv, math, sys
a, s, m0, m6, hz = (list(csv.reader(open(f))) for f in sys.argv[1:])
Om = float(s[1][0])
w = [float(x) for x in s[1][1:5]]
lead = [float(a[1][2]) / Om] + [float(r[2]) for r in a[2:5]]
corr = [float(r[3]) for r in a[1:5]]
for k in range(4):
    e = w[k] / lead[k] - 1
    c = w[k] / (lead[k] * (1 + corr[k] / Om**2)) - 1
    assert abs(e) < 2 * abs(corr[k]) / Om**2 + 1e-11, (k, e)
    assert abs(c) < 1e-11, (k, c)  # the next term, (correction/Omega^2)^2, is below 1e-12
for k in range(1, 6):  # precession and the four massless locked tilts, their corrections
    assert abs(float(m6[k][2]) / float(m0[k][2]) - 1) < 1e-9, k
    assert abs(float(m6[k][3]) / float(m0[k][3]) - 1) < 1e-6, k
f = 1 / (2 * math.pi)
for k in range(1, 8):
    scale = f * f if k == 1 else f if k < 7 else 1
    assert abs(float(hz[k][2]) / (scale * float(a[k][2])) - 1) < 1e-14, k
    assert hz[k][3] == "nan" or abs(float(hz[k][3]) / (f * f * float(a[k][3])) - 1) < 1e-14, k
assert hz[0] == ["branch", "asymptote", "coefficient_hz", "correction_hz"]
PY
  # the Campbell plot: the excitation line, the N + 1 asymptotes, the crossings of critical
  local sw=(sweep "${rho[@]}" --n-branches 8 --omax 1600 --step 100)
  "$bin" "${sw[@]}" --asymptotes --orders 1 --plot m.svg > with.csv
  "$bin" "${sw[@]}" > without.csv
  cmp -s with.csv without.csv || fail "--orders/--asymptotes changed the CSV with mass"
  "$bin" critical -q --orders 1 "${rho[@]}" --n-branches 8 > c.csv
  python3 - m.svg c.csv <<'PY' || fail "Campbell overlay with mass"
import csv, sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = doc.getElementsByTagName("path")
assert sum(p.getAttribute("class") == "branch" for p in paths) == 8
overlay = [p for p in paths if p.getAttribute("class") == "overlay"]
assert len(overlay) == 1 + 8 + 1, f"{len(overlay)} overlay paths"
crossings = [r for r in list(csv.reader(open(sys.argv[2])))[1:] if float(r[2]) <= 1600]
circles = doc.getElementsByTagName("circle")
assert len(circles) == len(crossings) > 0, (len(circles), len(crossings))
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
assert "\u03c9 = 1\u03a9" in texts and "asymptotes" in texts
PY
}

case_sweep_campbell() {  # --orders and --asymptotes draw on the plot, the CSV is unchanged
  "$bin" sweep --orders 1 --asymptotes --plot campbell.svg > a.csv
  "$bin" sweep > b.csv
  cmp -s a.csv b.csv || fail "--orders/--asymptotes changed the CSV"
  python3 - campbell.svg <<'PY' || fail "Campbell overlay check failed"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = doc.getElementsByTagName("path")
assert sum(p.getAttribute("class") == "branch" for p in paths) == 6
overlay = [p for p in paths if p.getAttribute("class") == "overlay"]
assert len(overlay) == 1 + 6, f"{len(overlay)} overlay paths"
circles = doc.getElementsByTagName("circle")
assert len(circles) >= 1 and all(c.getAttribute("class") == "crossing" for c in circles)
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
assert "\u03c9 = 1\u03a9" in texts and "asymptotes" in texts
PY
}

case_sweep_sensitivity() {  # extra columns, wide and long, the same numbers
  "$bin" sweep --omax 20 --sensitivity L,Omega > w.csv
  local h="Omega,omega_1,omega_2,omega_3,omega_4,omega_5,omega_6,status"
  for p in L Omega; do for k in 1 2 3 4 5 6; do h="$h,domega_${k}_d$p"; done; done
  expect_eq "$(head -n 1 w.csv)" "$h" "wide header"
  expect_eq "$(wc -l < w.csv)" 22 "line count"
  "$bin" sweep --omax 20 --sensitivity L,Omega --format long > l.csv
  expect_eq "$(head -n 1 l.csv)" "Omega,branch,omega,status,domega_dL,domega_dOmega" "long header"
  # row Omega = 5, branch 4 of the long layout against the wide row
  expect_eq "$(awk -F, '$1 == 5 && $2 == 4 { print $5 "," $6 }' l.csv)" \
    "$(awk -F, '$1 == 5 { print $(8 + 4) "," $(8 + 6 + 4) }' w.csv)" "long vs wide values"
  # at Omega = 0 the slope of every branch is zero (omega is even in Omega)
  awk -F, 'NR == 2 { for (i = 15; i <= 20; ++i) if ($i * $i > 1e-18) exit 1 }' w.csv \
    || fail "slopes at Omega = 0 not zero: $(sed -n 2p w.csv)"
}

case_refine() {  # --refine: the avoided crossings on stderr or in --crossings FILE
  "$bin" sweep --refine -q -o main.csv 2> err.csv
  "$bin" sweep -o plain.csv
  cmp -s main.csv plain.csv || fail "--refine changed the main CSV"
  expect_eq "$(head -n 1 err.csv)" \
    "lower_branch,upper_branch,Omega,Omega_error,gap,omega_lower,omega_upper,kind,status" "header"
  # the paper's figure 3: branches 1-2 closest at Omega = 0, 2-3 at small Omega, both avoided
  expect_eq "$(awk -F, '$1 == 1 { print $3 "," $8 }' err.csv)" "0,avoided" "1-2 row"
  local row
  row=$(awk -F, '$1 == 2' err.csv)
  expect_eq "$(echo "$row" | cut -d, -f8,9)" "avoided,ok" "2-3 kind and status"
  echo "$row" | awk -F, '{ exit !($3 > 0 && $3 < 100 && $4 <= 1e-9 && $5 > 0) }' \
    || fail "2-3 row out of range: $row"
  # the gap at Omega* is below the gap on the grid rows either side of it
  awk -F, -v x="$(echo "$row" | cut -d, -f3)" -v g="$(echo "$row" | cut -d, -f5)" \
    'NR > 1 && ($1 == int(x) || $1 == int(x) + 1) { n++; if ($4 - $3 <= g) bad = 1 }
     END { exit !(n == 2 && !bad) }' main.csv || fail "2-3 gap not below its grid neighbours"
  # the report's branch values are what a sweep at exactly Omega* gives
  local x expected
  x=$(echo "$row" | cut -d, -f3)
  expected=$("$bin" sweep --omin "$x" --omax "$x" | tail -n 1 | cut -d, -f3,4)
  expect_eq "$(echo "$row" | cut -d, -f6,7)" "$expected" "branch values at Omega*"
  "$bin" sweep -q --crossings c.csv -o /dev/null 2> err2.txt
  cmp -s c.csv err.csv || fail "--crossings FILE differs from the stderr report"
  [ ! -s err2.txt ] || fail "stderr not empty with --crossings: $(cat err2.txt)"
  # the parallel gyroscope's axial mode is crossed exactly by the nutation branch
  "$bin" sweep --model parallel --omax 30000 --step 10 -q --crossings p.csv -o /dev/null
  expect_eq "$(awk -F, '$1 == 4 { print $2 "," $8 }' p.csv)" "5,crossing" "parallel 4-5"
}

case_map_csv() {  # map: long rows per parameter value, each block the sweep at that value
  "$bin" map --vary L --from 0.1 --to 0.5 --count 3 --omax 20 -o m.csv
  expect_eq "$(head -n 1 m.csv)" "L,Omega,branch,omega,status" "header"
  expect_eq "$(wc -l < m.csv)" $((3 * 21 * 6 + 1)) "line count"
  expect_eq "$(tail -n +2 m.csv | cut -d, -f1 | uniq | tr '\n' ' ')" "0.1 0.3 0.5 " "L values"
  local v
  for v in 0.1 0.3 0.5; do
    "$bin" sweep --L "$v" --omax 20 --format long | tail -n +2 > s.csv
    awk -F, -v v="$v" 'NR > 1 && $1 == v' m.csv | cut -d, -f2- | cmp -s - s.csv \
      || fail "map rows for L = $v differ from sweep --L $v"
  done
  # a square plate's thickness or nu: one plate solve, rescaled (docs/equations.md §6.6); each
  # block is the fresh sweep at that value to rounding
  local var
  for var in "thickness 0.004 0.02" "nu -0.8 0.45"; do
    set -- $var
    "$bin" map --base rectangular-plate --side-z 3 --vary "$1" --from "$2" --to "$3" --count 3 \
      --omax 40 --step 20 -o mp.csv
    for v in $(tail -n +2 mp.csv | cut -d, -f1 | uniq); do
      "$bin" sweep --base rectangular-plate --side-z 3 --"$1" "$v" --omax 40 --step 20 \
        --format long | tail -n +2 > s.csv
      awk -F, -v v="$v" 'NR > 1 && $1 == v' mp.csv | cut -d, -f2- | paste -d, - s.csv |
        awk -F, '{ d = ($3 - $7) / $7; if ($4 != $8 || d * d > 1e-24) bad = 1 } END { exit bad }' \
        || fail "map --vary $1 = $v on a rectangular plate differs from the sweep beyond 1e-12"
    done
  done
  # --vary side: a square plate's side, each block the sweep with --side
  "$bin" map --base square-plate --vary side --from 1.5 --to 2.5 --count 2 --omax 40 --step 20 \
    -o sq.csv
  expect_eq "$(head -n 1 sq.csv)" "side,Omega,branch,omega,status" "--vary side header"
  "$bin" sweep --base square-plate --side 2.5 --omax 40 --step 20 --format long | tail -n +2 > s.csv
  awk -F, 'NR > 1 && $1 == 2.5' sq.csv | cut -d, -f2- | cmp -s - s.csv ||
    fail "map --vary side = 2.5 differs from sweep --side 2.5"
  # --log: geometric values, end points exact; any parameter, any model
  "$bin" map --model parallel --vary thickness --from 0.001 --to 0.1 --count 3 --log \
    --base circular-plate --omax 0 -o t.csv
  expect_eq "$(tail -n +2 t.csv | cut -d, -f1 | uniq | tr '\n' ' ')" "0.001 0.01 0.1 " "log values"
  expect_eq "$(tail -n +2 t.csv | cut -d, -f3 | sort -u | tr '\n' ' ')" "1 2 3 4 5 " "parallel branches"
  "$bin" map --vary Iz --from 1 --to 1 --count 1 --omax 5 | tail -n +2 | cut -d, -f2- > a.csv
  "$bin" sweep --Iz 1 --omax 5 --format long | tail -n +2 | cmp -s - a.csv || fail "--vary Iz"
}

case_map_svg() {  # map --plot: a colour map with colour bar and labels; contour lines
  "$bin" map --vary L --from 0.05 --to 1 --count 40 --omax 800 --step 4 --plot m.svg -o /dev/null
  "$bin" map --vary L --from 0.05 --to 1 --count 40 --omax 800 --step 4 --contours --plot c.svg \
    -o /dev/null
  python3 - m.svg c.svg <<'PY' || fail "map SVG check failed"
import sys, xml.dom.minidom
m = xml.dom.minidom.parse(sys.argv[1])
texts = [t.firstChild.data for t in m.getElementsByTagName("text") if t.firstChild]
for label in ["gyricity \u03a9 [rad/s]", "Z-beam length [m]", "\u03c9\u2081 [rad/s]"]:
    assert label in texts, label
fills = {r.getAttribute("fill") for r in m.getElementsByTagName("rect")}
assert len(fills) > 40, f"{len(fills)} colours"  # the 48 colours of the colour bar and cells
assert "Perpendicular gyroscope (clamped base): branch 1" in m.getElementsByTagName("title")[0].firstChild.data
c = xml.dom.minidom.parse(sys.argv[2])
paths = [p for p in c.getElementsByTagName("path") if p.getAttribute("class") == "contour"]
assert len(paths) == 6, f"{len(paths)} contour paths"
assert all(p.getAttribute("d").startswith("M") for p in paths)
# each level's label: a multiple of its branch's step (the legend's "every S"), at the middle
# of one of that branch's segments, inside the plot, overlapping no other label
texts = [t for t in c.getElementsByTagName("text")]
steps = [float(t.firstChild.data.split()[1]) for t in texts if t.firstChild and t.firstChild.data.startswith("every ")]
assert len(steps) == 6, steps
labels = [t for t in texts if t.getAttribute("class") == "contour-label"]
assert len(labels) >= 6, len(labels)
frame = max((r for r in c.getElementsByTagName("rect") if r.getAttribute("fill") == "none"),
            key=lambda r: float(r.getAttribute("width")))
fx, fy = float(frame.getAttribute("x")), float(frame.getAttribute("y"))
fw, fh = float(frame.getAttribute("width")), float(frame.getAttribute("height"))
boxes, seen = [], set()
for t in labels:
    k = [p.getAttribute("stroke") for p in paths].index(t.getAttribute("fill"))
    seen.add(k)
    v, x, y = float(t.firstChild.data), float(t.getAttribute("x")), float(t.getAttribute("y")) - 3
    assert abs(v / steps[k] - round(v / steps[k])) < 1e-9, (v, steps[k])
    d = paths[k].getAttribute("d").replace("M", " ").replace("L", " ").split()
    pts = [tuple(map(float, q.split(","))) for q in d]
    mids = [((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a, b in zip(pts[::2], pts[1::2])]
    assert min((mx - x) ** 2 + (my - y) ** 2 for mx, my in mids) < 0.2 ** 2, (v, x, y)
    w = 0.6 * 9 * len(t.firstChild.data) / 2
    box = (x - w, y - 4.5, x + w, y + 4.5)
    assert fx <= box[0] and box[2] <= fx + fw and fy <= box[1] and box[3] <= fy + fh, box
    assert not any(b[0] < box[2] and box[0] < b[2] and b[1] < box[3] and box[1] < b[3] for b in boxes)
    boxes.append(box)
assert len(seen) == 6, seen  # every branch labelled
PY
  # the plot options: --show-branches and --legend for the contours, --omega-range for the scale
  local A=(--vary L --from 0.1 --to 1 --count 12 --omax 1600 --step 80 -o /dev/null -q)
  "$bin" map "${A[@]}" --contours --show-branches 2,5 --legend second,fifth --omega-range 0:600 --plot c2.svg
  "$bin" map "${A[@]}" --contours --legend none --plot c0.svg
  "$bin" map "${A[@]}" --branch 1 --omega-range 5:20 --plot b1.svg
  python3 - c2.svg c0.svg b1.svg <<'PY' || fail "map's plot options"
import sys, xml.dom.minidom
docs = [xml.dom.minidom.parse(n) for n in sys.argv[1:]]
def texts(d, cls=None):
    return [t.firstChild.data for t in d.getElementsByTagName("text")
            if t.firstChild and (cls is None or t.getAttribute("class") == cls)]
c2, c0, b1 = docs
paths = [p for p in c2.getElementsByTagName("path") if p.getAttribute("class") == "contour"]
assert len(paths) == 2, len(paths)
assert "second" in texts(c2) and "fifth" in texts(c2) and "branch 1" not in texts(c2)
assert all(float(v) <= 600 for v in texts(c2, "contour-label")), texts(c2, "contour-label")
assert c2.getElementsByTagName("title")[0].firstChild.data.endswith("contours of branches 2, 5")
assert len([p for p in c0.getElementsByTagName("path") if p.getAttribute("class") == "contour"]) == 6
assert not [t for t in texts(c0) if t.startswith("every ") or t.startswith("branch ")], texts(c0)
ticks = [float(t) for t in texts(b1) if t.replace(".", "").isdigit()]
bar = [t for t in b1.getElementsByTagName("text") if t.getAttribute("text-anchor") == "start"
       and t.firstChild and t.firstChild.data.replace(".", "").isdigit()]
values = [float(t.firstChild.data) for t in bar]
assert min(values) == 5 and max(values) == 20, values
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
  grep -q "<title>Modes of the perpendicular gyroscope, Ω = 400 rad/s, clamped base</title>" m.svg ||
    fail "the modes plot's title: $(grep -o '<title>[^<]*' m.svg)"
  # --show-branches: those panels only, their captions the CSV's frequencies; the CSV keeps all
  "$bin" modes --Omega 400 --show-branches 2,5 --plot s.svg > s.csv
  expect_eq "$(tail -n +2 s.csv | wc -l)" 6 "CSV rows with --show-branches"
  python3 - s.svg s.csv <<'PY' || fail "modes --show-branches"
import csv, re, sys, xml.dom.minidom
texts = [t.firstChild.data for t in xml.dom.minidom.parse(sys.argv[1]).getElementsByTagName("text")
         if t.firstChild]
caps = [t for t in texts if re.match(r"branch \d: ", t)]
rows = {r["branch"]: float(r["omega"]) for r in csv.DictReader(open(sys.argv[2]))}
assert [c.split(":")[0] for c in caps] == ["branch 2", "branch 5"], caps
for c in caps:
    k, w = re.match(r"branch (\d): (\S+) rad/s", c).groups()
    assert abs(float(w) / rows[k] - 1) < 1e-5, (c, rows[k])
PY
}

case_modes_mass() {  # beams with mass: the massless modes as rho -> 0, the plot, the plate
  # rho = 1e-6: every column of the massless modes (docs/equations.md §26.9); the library's
  # tests measure 1e-8 of the mode's size, here 1e-6 of the row's largest entry (1)
  "$bin" modes --Omega 300 --rho-x 1e-6 --rho-z 1e-6 --junction-angle 70 --base log-plate > ml.csv
  "$bin" modes --Omega 300 --junction-angle 70 --base log-plate > m0.csv
  python3 - ml.csv m0.csv <<'PY' || fail "modes with rho 1e-6 differ from the massless modes"
import csv, sys
a, b = (list(csv.DictReader(open(n))) for n in sys.argv[1:3])
assert len(a) == len(b) == 6 and list(a[0]) == list(b[0])
for ra, rb in zip(a, b):
    for k in ra:
        if k in ("branch", "status", "sense") or k.endswith("whirl"):
            assert ra[k] == rb[k], (ra["branch"], k, ra[k], rb[k])
        elif k != "residual":  # each route's own
            assert abs(float(ra[k]) - float(rb[k])) < 1e-6, (ra["branch"], k, ra[k], rb[k])
PY
  # the parallel gyroscope on a beam with mass: its massless tip columns as rho -> 0, and N rows
  "$bin" modes --model parallel --Omega 300 --rho-x 1e-6 --base circular-plate > pl.csv
  "$bin" modes --model parallel --Omega 300 --base circular-plate > p0.csv
  "$bin" modes --model parallel --Omega 300 --rho-x 2700 --n-branches 8 --base circular-plate > ph.csv
  python3 - pl.csv p0.csv ph.csv <<'PY' || fail "parallel modes with mass"
import csv, sys
a, b, h = (list(csv.DictReader(open(n))) for n in sys.argv[1:4])
assert len(a) == len(b) == 5 and list(a[0]) == list(b[0]) == list(h[0]), (len(a), len(b))
# circular orbits tie |v| and |w|, so the phase each route scales by may differ: the
# amplitudes' moduli, the frequencies, whirls and ellipticities are compared
for ra, rb in zip(a, b):
    for k in ra:
        if k in ("branch", "status", "sense") or k.endswith("whirl"):
            assert ra[k] == rb[k], (ra["branch"], k, ra[k], rb[k])
        elif k.endswith("_re"):
            m = [abs(complex(float(r[k]), float(r[k[:-3] + "_im"]))) for r in (ra, rb)]
            assert abs(m[0] - m[1]) < 1e-6, (ra["branch"], k, m)
        elif not k.endswith("_im") and k != "residual":
            assert abs(float(ra[k]) - float(rb[k])) < 1e-6, (ra["branch"], k, ra[k], rb[k])
assert [r["branch"] for r in h] == [str(k) for k in range(1, 9)]
assert all(r["status"] == "ok" and float(r["residual"]) < 1e-10 for r in h), h
omegas = [float(r["omega"]) for r in h]
assert omegas == sorted(omegas) and omegas[0] < float(b[0]["omega"])  # the beam's mass lowers it
PY
  # the plot: one panel per branch, captions the CSV's frequencies, the densities in the title
  "$bin" modes --Omega 300 --rho-x 7800 --rho-z 7800 --n-branches 9 --plot mm.svg > mm.csv
  "$bin" modes --Omega 300 --rho-x 7800 --rho-z 7800 --n-branches 9 --show-branches 2,8 \
    --plot ms.svg -o ms.csv
  cmp -s mm.csv ms.csv || fail "--show-branches changed the CSV"
  python3 - mm.svg ms.svg mm.csv <<'PY' || fail "modes --plot with mass"
import csv, re, sys, xml.dom.minidom
rows = {r["branch"]: float(r["omega"]) for r in csv.DictReader(open(sys.argv[3]))}
for name, want in ((sys.argv[1], [str(k) for k in range(1, 10)]), (sys.argv[2], ["2", "8"])):
    doc = xml.dom.minidom.parse(name)
    title = doc.getElementsByTagName("title")[0].firstChild.data
    assert title.endswith("clamped base, \u03c1x = 7800, \u03c1z = 7800 kg/m\u00b3"), title
    texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
    caps = [re.match(r"branch (\d+): (\S+) rad/s", t).groups() for t in texts
            if re.match(r"branch \d+: ", t)]
    assert [k for k, _ in caps] == want, caps
    for k, w in caps:
        assert abs(float(w) / rows[k] - 1) < 1e-5, (k, w, rows[k])
    # the X-beam (blue) and the Z-beam (red) drawn from the fields: 97 points each
    lines = [p for p in doc.getElementsByTagName("polyline")
             if p.getAttribute("stroke") in ("#0072B2", "#D55E00")]
    assert len(lines) == 2 * len(want), len(lines)
    assert all(len(p.getAttribute("points").split()) == 97 for p in lines)
PY
  render mm.svg
  # plate with mass: its field at the inclusion's rim is the rigid motion of the base that
  # modes writes, u = U_p - a (phi_z cos t + phi_y sin t); and rho -> 0 gives the massless plate
  "$bin" modes --Omega 300 --rho-x 7800 --rho-z 2000 --base circular-plate --branch 4 > pm.csv
  "$bin" plate --Omega 300 --rho-x 7800 --rho-z 2000 --base circular-plate --branch 4 \
    --plot pm.svg -o pf.csv
  python3 - pm.csv pf.csv <<'PY' || fail "plate with mass against the modes' base motion"
import cmath, csv, math, sys
m = next(csv.DictReader(open(sys.argv[1])))
z = lambda k: complex(float(m[k + "_re"]), float(m[k + "_im"]))
Up, py, pz = z("base_Up"), z("base_phiy"), z("base_phiz")
rim = [r for r in csv.DictReader(open(sys.argv[2])) if r["r"] == "0.02"]  # a_x = 0.02 m
assert len(rim) == 72
big = max(abs(Up), 0.02 * abs(py), 0.02 * abs(pz))
for r in rim:
    t = float(r["theta"])
    want = Up - 0.02 * (pz * math.cos(t) + py * math.sin(t))
    got = complex(float(r["u_re"]), float(r["u_im"]))
    assert abs(got - want) < 1e-9 * big, (t, got, want)
PY
  grep -q "<title>Plate under branch 4 ([0-9.]* rad/s), Ω = 300 rad/s, circular-plate base, ρx = 7800, ρz = 2000 kg/m³</title>" pm.svg ||
    fail "the plate plot's title with mass: $(grep -o '<title>[^<]*' pm.svg)"
  "$bin" plate --Omega 300 --rho-x 1e-9 --rho-z 1e-9 --base circular-plate --branch 3 -o p1.csv
  "$bin" plate --Omega 300 --base circular-plate --branch 3 -o p0.csv
  python3 - p1.csv p0.csv <<'PY' || fail "plate with rho 1e-9 differs from the massless plate"
import csv, sys
a, b = (list(csv.DictReader(open(n))) for n in sys.argv[1:3])
big = max(abs(float(r[k])) for r in b for k in ("u_re", "u_im"))
assert len(a) == len(b)
for ra, rb in zip(a, b):
    for k in ("u_re", "u_im"):
        assert abs(float(ra[k]) - float(rb[k])) < 1e-7 * big, (ra, rb)
PY
}

case_plate_outputs() {  # the polar-grid CSV and the SVG, written atomically
  "$bin" plate --base circular-plate --Omega 400 --branch 3 --frames 6 --plot c.svg -o f.csv
  expect_eq "$(head -n 1 f.csv)" "r,theta,y,z,u_re,u_im" "header"
  expect_eq "$(wc -l < f.csv)" $((41 * 72 + 1)) "line count"
  # clamped edge: zero deflection on the last ring
  awk -F, 'NR > 1 && $1 == 1 && ($5 > 1e-12 || $5 < -1e-12) { exit 1 }' f.csv || fail "edge"
  grep -q "<svg" c.svg || fail "no SVG"
  grep -q "<title>Plate under branch 3 ([0-9.]* rad/s), Ω = 400 rad/s, circular-plate base" c.svg ||
    fail "the plate plot's title: $(grep -o '<title>[^<]*' c.svg)"
  # a colour bar from -1 to +1 of the largest deflection; at Omega = 0 (a standing pattern) no
  # crest on the two flat frames
  "$bin" plate --base circular-plate --Omega 0 --branch 1 --frames 4 --plot z.svg
  python3 - c.svg z.svg <<'PY' || fail "the plate plot's colour bar or crests"
import sys, xml.dom.minidom
for name, crests in ((sys.argv[1], 6), (sys.argv[2], 2)):
    doc = xml.dom.minidom.parse(name)
    bar = [g for g in doc.getElementsByTagName("g") if g.getAttribute("class") == "colour-bar"]
    assert len(bar) == 1, name
    assert len(bar[0].getElementsByTagName("rect")) == 32, name  # 31 swatches and the frame
    labels = [t.firstChild.data for t in bar[0].getElementsByTagName("text")]
    assert labels[:3] == ["\u22121", "0", "+1"], labels
    found = [c for c in doc.getElementsByTagName("circle") if c.getAttribute("class") == "crest"]
    assert len(found) == crests, (name, len(found))
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
assert "ωt = 90° (flat)" in texts and "ωt = 270° (flat)" in texts and "ωt = 180°" in texts
PY
  render z.svg
}

case_sweep_whirl() {  # whirl columns: the modes command's labels; Omega = 0 flat; -Omega alike
  "$bin" sweep --omin -1600 --omax 1600 --step 400 > plain.csv
  "$bin" sweep --omin -1600 --omax 1600 --step 400 --whirl > w.csv
  local h="Omega,omega_1,omega_2,omega_3,omega_4,omega_5,omega_6,status"
  for k in 1 2 3 4 5 6; do h="$h,whirl_$k"; done
  expect_eq "$(head -n 1 w.csv)" "$h" "wide header"
  # the other columns are the plain sweep's, byte for byte
  expect_eq "$(cut -d, -f1-8 w.csv | md5sum)" "$(md5sum < plain.csv)" "columns without --whirl"
  for om in -1600 -400 400 1600; do
    "$bin" modes --Omega $om > m.csv
    expect_eq "$(awk -F, -v om=$om '$1 == om { print $9 "," $10 "," $11 "," $12 "," $13 "," $14 }' w.csv)" \
      "$(tail -n +2 m.csv | awk -F, '{ printf "%s%s", (NR > 1 ? "," : ""), ($6 == "ok" ? $3 : "undetermined") }')" \
      "sweep against modes at Omega = $om"
  done
  expect_eq "$(awk -F, '$1 == 0 { print $9 $10 $11 $12 $13 $14 }' w.csv)" \
    linearlinearlinearlinearlinearlinear "Omega = 0"
  for om in 400 800 1200 1600; do
    expect_eq "$(awk -F, -v om=-$om '$1 == om { print $9 $10 $11 $12 $13 $14 }' w.csv)" \
      "$(awk -F, -v om=$om '$1 == om { print $9 $10 $11 $12 $13 $14 }' w.csv)" "-Omega = $om"
  done
  expect_eq "$(awk -F, '$1 == 1600 { print $9 "," $14 }' w.csv)" backward,forward \
    "precession and nutation"
  # long layout: a whirl column per row, the same labels
  "$bin" sweep --omin -1600 --omax 1600 --step 400 --whirl --format long > l.csv
  expect_eq "$(head -n 1 l.csv)" "Omega,branch,omega,status,whirl" "long header"
  expect_eq "$(awk -F, '$1 == 800 { printf "%s,", $5 }' l.csv)" \
    "$(awk -F, '$1 == 800 { print $9 "," $10 "," $11 "," $12 "," $13 "," $14 "," }' w.csv)" "long vs wide"
  # with --sensitivity: the whirl columns come last
  "$bin" sweep --omax 20 --sensitivity L --whirl > s.csv
  expect_eq "$(head -n 1 s.csv | cut -d, -f15-)" \
    "whirl_1,whirl_2,whirl_3,whirl_4,whirl_5,whirl_6" "after the sensitivities"
  # the other models: parallel has five branches, its double roots at Omega = 0 no single mode
  "$bin" sweep --model parallel --omax 400 --step 400 --whirl > p.csv
  expect_eq "$(head -n 1 p.csv | cut -d, -f8-)" "whirl_1,whirl_2,whirl_3,whirl_4,whirl_5" "parallel header"
  expect_eq "$(sed -n 2p p.csv | cut -d, -f8-)" \
    "undetermined,undetermined,undetermined,undetermined,linear" "parallel Omega = 0"
  expect_eq "$(sed -n 3p p.csv | cut -d, -f8-)" "backward,forward,backward,forward,linear" \
    "parallel Omega = 400"
  # the labels are computed on the threads: the same bytes with one and two
  "$bin" sweep --whirl --omax 1600 --step 0.5 --threads 1 > t1.csv
  "$bin" sweep --whirl --omax 1600 --step 0.5 --threads 2 > t2.csv
  cmp -s t1.csv t2.csv || fail "--whirl depends on the thread count"
  # a failed point gets no label
  local rc=0
  "$bin" sweep --omin 1e200 --omax 1e200 --whirl -o f.csv 2> /dev/null || rc=$?
  expect_eq "$rc" 3 "exit code of a failed point"
  expect_eq "$(tail -n 1 f.csv | cut -d, -f8-)" \
    "failed,undetermined,undetermined,undetermined,undetermined,undetermined,undetermined" \
    "failed point"
}

case_modes_models() {  # modes of the Ex-CTBC and parallel models: tip columns, same labels
  "$bin" modes --Omega 400 --model ex-ctbc > e.csv
  "$bin" modes --Omega 400 > m.csv
  expect_eq "$(head -n 1 e.csv | cut -d, -f1-9)" \
    "branch,omega,whirl,ellipticity,residual,status,sense,axis_whirl,axis_ellipticity" "header"
  expect_eq "$(cut -d, -f3 e.csv)" "$(cut -d, -f3 m.csv)" "ex-ctbc and two-beam labels"
  awk -F, 'NR > 1 && !($5 < 1e-13) { exit 1 }' e.csv || fail "ex-ctbc residual: $(cat e.csv)"
  "$bin" modes --Omega 400 --model parallel --branch 5 > p.csv
  expect_eq "$(wc -l < p.csv)" 2 "one branch"
  expect_eq "$(head -n 1 p.csv | tr , '\n' | grep -c '^tip_.*_re$')" 5 "five tip DOFs"
  expect_eq "$(sed -n 2p p.csv | cut -d, -f3)" linear "axial mode"
}

case_plate_animate() {  # one animated disc: well-formed, F keyframes everywhere, small
  "$bin" plate --base circular-plate --Omega 400 --branch 1 --frames 12 --animate --plot a.svg
  "$bin" modes --base circular-plate --Omega 400 --branch 1 > m.csv
  python3 - a.svg 12 m.csv <<'PY' || fail "animated SVG check failed"
import csv, math, os, sys, xml.dom.minidom
name, frames = sys.argv[1], int(sys.argv[2])
doc = xml.dom.minidom.parse(name)
anims = doc.getElementsByTagName("animate")
cells = [a for a in anims if a.getAttribute("attributeName") == "fill"]
assert len(cells) > 100, f"{len(cells)} animated cells"
for a in anims:
    assert len(a.getAttribute("values").split(";")) == frames, a.getAttribute("values")
    assert a.getAttribute("calcMode") == "discrete" and a.getAttribute("repeatCount") == "indefinite"
assert len(doc.getElementsByTagName("text")) >= frames
phases = [t for t in doc.getElementsByTagName("text") if t.getAttribute("class") == "phase"]
assert len(phases) == frames, len(phases)
assert os.path.getsize(name) < 600_000, os.path.getsize(name)
# the crest ring travels round the base in the sense of the base tilts' orbit, taken from the
# modes CSV: Im(phi_z conj(phi_y)) > 0 turns from +y to +z, counterclockwise on the page (z up)
row = next(csv.DictReader(open(sys.argv[3])))
pz = complex(float(row["base_phiz_re"]), float(row["base_phiz_im"]))
py = complex(float(row["base_phiy_re"]), float(row["base_phiy_im"]))
sense = 1 if (pz * py.conjugate()).imag > 0 else -1
ring = [c for c in doc.getElementsByTagName("circle") if c.getAttribute("class") == "crest"][0]
ring_anim = {a.getAttribute("attributeName"): a.getAttribute("values")
             for a in ring.getElementsByTagName("animate")}
xs, ys = ([float(v) for v in ring_anim[k].split(";")] for k in ("cx", "cy"))
assert ring_anim["visibility"] == ";".join(["visible"] * frames), ring_anim["visibility"]
rim = max(doc.getElementsByTagName("circle"), key=lambda c: float(c.getAttribute("r")))
cx, cy = float(rim.getAttribute("cx")), float(rim.getAttribute("cy"))
ang = [math.atan2(-(y - cy), x - cx) for x, y in zip(xs, ys)]
steps = [(ang[(k + 1) % frames] - ang[k] + math.pi) % (2 * math.pi) - math.pi for k in range(frames)]
# never backwards, one full turn per period (a flat tilt orbit makes the crest dwell and jump)
assert all(s * sense >= 0 for s in steps), (sense, steps)
assert abs(sum(steps) - 2 * math.pi * sense) < 1e-9, (sense, steps)
PY
  # at Omega = 0 the pattern stands (the mode is real, its largest junction unknown 1): the plate
  # is flat at 90 and 270 degrees, where no crest is marked
  "$bin" plate --base circular-plate --Omega 0 --branch 1 --frames 4 --animate --plot s.svg
  python3 - s.svg <<'PY' || fail "the standing pattern's crest"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
ring = [c for c in doc.getElementsByTagName("circle") if c.getAttribute("class") == "crest"][0]
vis = [a.getAttribute("values") for a in ring.getElementsByTagName("animate")
       if a.getAttribute("attributeName") == "visibility"]
assert vis == ["visible;hidden;visible;hidden"], vis
phases = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.getAttribute("class") == "phase"]
assert phases == ["ωt = 0°", "ωt = 90° (flat)", "ωt = 180°", "ωt = 270° (flat)"], phases
PY
  # the frame grid for comparison is several times larger
  "$bin" plate --base circular-plate --Omega 400 --branch 1 --frames 12 --plot g.svg
  [ "$(wc -c < a.svg)" -lt "$(( $(wc -c < g.svg) / 3 ))" ] || fail "animation not smaller"
}

# The commands as the top-level help lists them.
help_commands() {
  "$bin" --help | awk '/^Commands:/ { on = 1; next } /^$/ { on = 0 } on && /^  [a-z]/ { print $1 }'
}

case_help_command() {  # 'perpgyro help CMD' is 'perpgyro CMD --help', for every command
  local commands rc
  commands=$(help_commands)
  [ "$(echo "$commands" | wc -l)" -ge 8 ] || fail "commands in the top-level help: $commands"
  for c in $commands; do
    rc=0
    "$bin" help "$c" > a.txt 2> err.txt || rc=$?
    expect_eq "$rc" 0 "exit code of 'help $c'"
    [ ! -s err.txt ] || fail "help $c: stderr not empty: $(cat err.txt)"
    "$bin" "$c" --help > b.txt
    grep -q "^Usage: perpgyro $c " b.txt || fail "$c --help: no usage line"
    cmp -s a.txt b.txt || fail "'help $c' differs from '$c --help'"
  done
  "$bin" help > a.txt
  "$bin" --help | cmp -s - a.txt || fail "'help' differs from '--help'"
}

case_unknown_command() {  # exit 2, one line naming every command, nothing on stdout
  local commands rc word
  commands=$(help_commands)
  for word in frobnicate swep --frobnicate "help frobnicate"; do
    rc=0
    # shellcheck disable=SC2086  # "help frobnicate" is two words
    "$bin" $word > out.txt 2> err.txt || rc=$?
    expect_eq "$rc" 2 "exit code of '$word'"
    [ ! -s out.txt ] || fail "$word: stdout not empty"
    expect_eq "$(wc -l < err.txt)" 1 "stderr lines of '$word'"
    for c in $commands; do
      grep -qw -- "$c" err.txt || fail "'$word': the error does not name '$c': $(cat err.txt)"
    done
  done
  grep -qF "(commands: $(echo $commands | sed 's/ /, /g'))" <("$bin" frobnicate 2>&1) ||
    fail "the unknown-command list is not the help's"
}

case_same_file() {  # --plot, --output and --crossings: one file under two names is refused
  local rc
  same() {  # EXPECT ARGS...: exit 2, the message, x.csv and its link untouched, no temporaries
    local expect=$1
    shift
    rc=0
    "$bin" "$@" > out.txt 2> err.txt || rc=$?
    expect_eq "$rc" 2 "exit code of $*"
    grep -qF -- "$expect" err.txt || fail "$*: stderr lacks '$expect': $(cat err.txt)"
    cmp -s x.csv keep.csv || fail "$*: x.csv changed"
    expect_eq "$(ls -A | tr '\n' ' ')" "$listing" "directory contents after $*"
  }
  local listing="err.txt keep.csv link.csv out.txt sub x.csv "
  printf 'Omega,old\n1,2\n' > x.csv
  cp x.csv keep.csv
  ln -s x.csv link.csv
  mkdir sub
  local plot="--plot and --output name the same file" pair a b
  for pair in "x.csv ./x.csv" "x.csv link.csv" "x.csv sub/../x.csv" "x.csv $PWD/x.csv" \
              "new.csv ./new.csv"; do
    read -r a b <<< "$pair"
    same "$plot" sweep --omax 1 -o "$a" --plot "$b"
    same "$plot" compare --omax 1 -o "$b" --plot "$a"
    same "$plot" map --vary L --from 0.1 --to 0.2 --count 2 --omax 1 -o "$a" --plot "$b"
    same "$plot" modes --Omega 1 -o "$a" --plot "$b"
    same "$plot" plate --base circular-plate --Omega 1 --branch 1 -o "$a" --plot "$b"
    same "--crossings and --output name the same file" sweep --omax 1 --crossings "$b" -o "$a"
    same "--crossings and --plot name the same file" sweep --omax 1 --crossings "$a" --plot "$b"
  done
  # a hard link, a dangling symbolic link to a new file, "./" before a new file (issue 17)
  ln x.csv hard.csv
  listing="err.txt hard.csv keep.csv link.csv out.txt sub x.csv "
  same "$plot" sweep --omax 1 -o x.csv --plot hard.csv
  same "$plot" modes --Omega 1 -o hard.csv --plot x.csv
  same "--crossings and --plot name the same file" sweep --omax 1 --crossings hard.csv --plot x.csv
  rm hard.csv
  ln -s new.csv dangling.csv
  listing="dangling.csv err.txt keep.csv link.csv out.txt sub x.csv "
  same "$plot" sweep --omax 1 -o new.csv --plot dangling.csv
  same "$plot" compare --omax 1 -o dangling.csv --plot ./new.csv
  rm dangling.csv
  listing="err.txt keep.csv link.csv out.txt sub x.csv "
  same "$plot" sweep --omax 1 -o ./a.csv --plot a.csv
  same "$plot" map --vary L --from 0.1 --to 0.2 --count 2 --omax 1 -o a.csv --plot sub/../a.csv
  # the table on stdout, redirected into the plot's or the crossings' file (appending, so that
  # the shell truncates nothing), or the plot sent to stdout too
  local inode option
  inode=$(stat -c %i x.csv)
  for option in --plot --crossings; do
    rc=0
    "$bin" sweep --omax 1 "$option" x.csv >> x.csv 2> err.txt || rc=$?
    expect_eq "$rc" 2 "exit code of $option x.csv >> x.csv"
    grep -qF -- "$option and --output (stdout) name the same file 'x.csv'" err.txt ||
      fail "stdout into the $option file: $(cat err.txt)"
    cmp -s x.csv keep.csv || fail "x.csv changed"
    expect_eq "$(stat -c %i x.csv)" "$inode" "inode of x.csv"
  done
  same "--plot (stdout) and --output (stdout) name the same file" sweep --omax 1 --plot -
  # devices are not files to lose: /dev/null twice is fine
  "$bin" sweep --omax 1 -o /dev/null --plot /dev/null || fail "/dev/null twice refused"
  # two files of the same name in different directories are two files
  "$bin" sweep --omax 1 -o x.svg --plot sub/x.svg || fail "sub/x.svg taken for x.svg"
  [ -s sub/x.svg ] && head -n 1 x.svg | grep -q '^Omega,omega_1' || fail "outputs not written"
  rm x.svg
  # a dangling symbolic link is written through, to the file it names
  ln -s made.svg sub/link.svg
  "$bin" sweep --omax 1 -o /dev/null --plot sub/link.svg || fail "dangling link refused"
  [ -L sub/link.svg ] && [ -s sub/made.svg ] || fail "the link was replaced, not written through"
}

case_config_errors() {  # issue 17, item 2: a config that cannot be read names the reason
  local rc
  printf 'H = 2\n' > ok.ini
  bad() {  # EXPECT PATH
    rc=0
    "$bin" sweep --omax 1 --config "$2" > out.txt 2> err.txt || rc=$?
    expect_eq "$rc" 2 "exit code for --config $2"
    expect_eq "$(wc -l < err.txt)" 1 "stderr lines for --config $2"
    grep -qF -- "$1" err.txt || fail "--config $2: stderr lacks '$1': $(cat err.txt)"
    [ ! -s out.txt ] || fail "--config $2 wrote output"
  }
  mkdir dir.ini
  bad "error: --config: cannot read 'dir.ini': Is a directory" dir.ini
  bad "error: --config: cannot read 'none.ini': No such file or directory" none.ini
  bad "error: --config: cannot read 'ok.ini/x.ini': Not a directory" ok.ini/x.ini
  if [ "$(id -u)" -ne 0 ]; then  # root reads any file
    cp ok.ini locked.ini
    chmod 000 locked.ini
    bad "error: --config: cannot read 'locked.ini': Permission denied" locked.ini
  fi
  "$bin" params --config ok.ini > ok.txt
  grep -q '^H = 2 ' ok.txt || fail "a readable config not read"
}

case_junction_angle() {  # --junction-angle reaches every command through the parameter table
  "$bin" sweep --omax 50 > a.csv
  "$bin" sweep --omax 50 --junction-angle 90 > b.csv
  cmp -s a.csv b.csv || fail "--junction-angle 90 changed the sweep"
  # 180: a straight clamped beam of length H + L = 1.5, as the parallel gyroscope with H = 1.5,
  # plus the twist sqrt(GJ / (1.5 I1))
  "$bin" sweep --omin 300 --omax 300 --junction-angle 180 > s.csv
  "$bin" sweep --omin 300 --omax 300 --model parallel --H 1.5 > p.csv
  python3 - s.csv p.csv <<'PY' || fail "180 degrees is not the straight beam"
import csv, math, sys
s = [float(x) for x in list(csv.reader(open(sys.argv[1])))[1][1:7]]
p = [float(x) for x in list(csv.reader(open(sys.argv[2])))[1][1:6]]
twist = math.sqrt(26e9 * math.pi * 0.02**4 / 2 / (1.5 * 2))
want = sorted(p + [twist])
bad = [(a, b) for a, b in zip(s, want) if abs(a / b - 1) > 1e-10]
sys.exit(1 if bad else 0)
PY
  "$bin" sweep --omax 20 --junction-angle 120 --sensitivity junction-angle --whirl > w.csv
  head -n 1 w.csv | grep -q ',domega_1_djunction-angle,' || fail "sensitivity column: $(head -n 1 w.csv)"
  expect_eq "$(tail -n +2 w.csv | cut -d, -f8 | sort -u)" ok "sweep statuses"
  "$bin" compare --omax 20 --junction-angle 120 > c.csv || fail "compare"
  "$bin" map --vary junction-angle --from 60 --to 180 --count 3 --omax 20 -o m.csv
  expect_eq "$(tail -n +2 m.csv | cut -d, -f1 | uniq | tr '\n' ' ')" "60 120 180 " "map values"
  "$bin" sweep --junction-angle 120 --omax 20 --format long | tail -n +2 > s120.csv
  awk -F, '$1 == 120' m.csv | cut -d, -f2- | cmp -s - s120.csv || fail "map at 120 differs from sweep"
  "$bin" critical --orders 1 --junction-angle 120 > k.csv
  expect_eq "$(tail -n +2 k.csv | cut -d, -f5 | sort -u)" ok "critical statuses"
  "$bin" asymptotes -q --junction-angle 120 > as.csv
  expect_eq "$(tail -n 1 as.csv | cut -d, -f3)" 0.5 "nutation slope"
  "$bin" modes --Omega 100 --junction-angle 120 > mo.csv
  expect_eq "$(tail -n +2 mo.csv | wc -l)" 6 "modes rows"
  head -n 1 mo.csv | grep -q ',junction_u_re,' || fail "modes at 120: no junction columns"
  # the drawing tilted: the Z-beam at rest leans towards the base below 90, continues the
  # X-beam at 180 (the rest line's three points on one page line)
  local a
  for a in 60 180; do
    "$bin" modes --Omega 100 --junction-angle $a --plot "mo$a.svg" -o /dev/null
    render "mo$a.svg"
  done
  python3 - mo60.svg mo180.svg <<'PY' || fail "the tilted frame at rest"
import sys, xml.dom.minidom
def rest(name):
    for p in xml.dom.minidom.parse(name).getElementsByTagName("polyline"):
        if "stroke-dasharray" in p.getAttribute("style") + p.toxml():
            return [tuple(map(float, q.split(","))) for q in p.getAttribute("points").split()]
(b, j, t) = rest(sys.argv[1])[:3]
assert t[1] > j[1] and t[0] > j[0], (b, j, t)  # page y down: the tip below the junction
(b, j, t) = rest(sys.argv[2])[:3]
cross = (j[0] - b[0]) * (t[1] - b[1]) - (j[1] - b[1]) * (t[0] - b[0])
assert abs(cross) < 1e-6 * ((j[0] - b[0]) ** 2 + (j[1] - b[1]) ** 2) + 1, (b, j, t)
PY
  "$bin" plate --base circular-plate --branch 3 --Omega 100 --junction-angle 120 -o pl.csv
  expect_eq "$(tail -n +2 pl.csv | wc -l)" 2952 "plate field rows at 120"
  "$bin" params --junction-angle 120 > pa.ini
  grep -q '^junction-angle = 120 ' pa.ini || fail "params: $(grep junction pa.ini)"
  "$bin" sweep --omax 0 --config pa.ini | tail -n 1 > r1.csv
  "$bin" sweep --omax 0 --junction-angle 120 | tail -n 1 > r2.csv
  cmp -s r1.csv r2.csv || fail "params round trip"
  "$bin" sweep --omax 20 --model ex-ctbc --junction-angle 120 > e.csv
  "$bin" sweep --omax 20 --junction-angle 120 > q.csv
  python3 - e.csv q.csv <<'PY' || fail "ex-ctbc differs from perpendicular at 120 degrees"
import csv, sys
e = list(csv.reader(open(sys.argv[1])))[1:]
q = list(csv.reader(open(sys.argv[2])))[1:]
sys.exit(1 if any(abs(float(a) / float(b) - 1) > 1e-10 for r, t in zip(e, q) for a, b in zip(r[1:7], t[1:7])) else 0)
PY
}

# Issue 17, item 4: the written Omega values, against decimal literals (Python's Decimal).
omegas_are() {  # FILE COLUMN OMIN STEP COUNT OMAX: the column's values, in order of first
  # appearance, are the literals omin + i step (i < COUNT), and none exceeds OMAX
  python3 - "$@" <<'PY' || fail "Omega column of $1 (omin $3, step $4)"
import csv, sys
from decimal import Decimal
path, col, omin, step, count, omax = sys.argv[1:7]
col, count = int(col) - 1, int(count)
exact = [Decimal(omin) + i * Decimal(step) for i in range(count)]
# the text is the literal where the decimal has at most 15 digits, else its nearest double
want = [format(d.normalize(), "f") if len(d.normalize().as_tuple().digits) <= 15
        else repr(float(d)) for d in exact]
column = [r[col] for r in list(csv.reader(open(path)))[1:]]
seen = list(dict.fromkeys(column))
if [float(v) for v in seen] != [float(d) for d in exact] or seen != want:
    print("got", seen[:5], "...", seen[-3:], len(seen), "want", want[:5], "...", want[-3:], len(want))
    sys.exit(1)
if max(float(v) for v in column) > float(omax):
    sys.exit("a value above omax")
PY
}

case_decimal_grid() {  # every command that writes an Omega grid writes the intended decimals
  "$bin" sweep --omin 0.1 --omax 0.3 --step 0.1 > a.csv
  omegas_are a.csv 1 0.1 0.1 3 0.3
  awk -F, '$1 == 0.3 { n++ } END { exit n != 1 }' a.csv || fail "no row with Omega == 0.3"
  "$bin" sweep --omin 0 --omax 0.02 --step 0.001 --format long > b.csv
  omegas_are b.csv 1 0 0.001 21 0.02
  grep -q '^0.009,' b.csv || fail "0.009 not written as 0.009"
  "$bin" sweep --omin 1599.8 --omax 1599.9 --step 0.001 --whirl > c.csv
  omegas_are c.csv 1 1599.8 0.001 101 1599.9
  grep -q '^1599.889,' c.csv || fail "1599.889 not written as 1599.889"
  "$bin" sweep --omin 0 --omax 0.5 --step 0.1 --sensitivity Omega > d.csv
  omegas_are d.csv 1 0 0.1 6 0.5
  "$bin" compare --omin -0.3 --omax 0.3 --step 0.1 > e.csv  # -0.3 + 3 * 0.1 is 0
  omegas_are e.csv 1 -0.3 0.1 7 0.3
  "$bin" compare --bases clamped,log-plate --omin 0.7 --omax 2.1 --step 0.7 > f.csv
  omegas_are f.csv 1 0.7 0.7 3 2.1
  "$bin" map -q --vary L --from 0.1 --to 0.2 --count 2 --omin 0.1 --omax 0.3 --step 0.1 > g.csv
  omegas_are g.csv 2 0.1 0.1 3 0.3
  # omax a hair below a grid point: that point is left out, not written above omax
  "$bin" sweep --omin 0 --omax 0.29999999999 --step 0.1 > h.csv
  omegas_are h.csv 1 0 0.1 3 0.29999999999
  # 15 digits: 3 * 0.333333333333333 is 0.999999999999999, not the sum 0.9999999999999989
  "$bin" sweep --omin 0 --omax 1 --step 0.333333333333333 > i.csv
  omegas_are i.csv 1 0 0.333333333333333 4 1
  # a tiny step on a huge omin, beyond exact decimal arithmetic: the plain sums, all distinct
  "$bin" sweep --omin 1e6 --omax 1000000.000001 --step 1.23456789e-7 > j.csv
  python3 - j.csv <<'PY' || fail "omin 1e6, step 1.23456789e-7"
import csv, sys
col = [float(r[0]) for r in list(csv.reader(open(sys.argv[1])))[1:]]
sys.exit(col != [1e6 + i * 1.23456789e-7 for i in range(9)])
PY
}

# Issue 17, item 5: a root that is not usable is written nan, in both layouts; never -nan.
case_failed_roots_nan() {
  local rc=0
  "$bin" sweep --base circular-plate --thickness 1e-7 --omax 40 --format long -q > long.csv ||
    rc=$?
  "$bin" sweep --base circular-plate --thickness 1e-7 --omax 40 -q > wide.csv || rc=$?
  python3 - long.csv wide.csv <<'PY' || fail "failed roots carry numbers"
import csv, sys
long = list(csv.reader(open(sys.argv[1])))[1:]
wide = list(csv.reader(open(sys.argv[2])))[1:]
bad = {(r[0], int(r[1])) for r in long if r[3] in ("failed", "not_converged")}
if not bad:
    sys.exit("no failed root: the case no longer tests anything")
for r in long:
    if ((r[0], int(r[1])) in bad) != (r[2] == "nan"):
        sys.exit("long row " + ",".join(r))
for r in wide:
    for k in range(1, 7):
        if ((r[0], k) in bad) != (r[k] == "nan"):
            sys.exit("wide row " + ",".join(r))
PY
  rc=0
  "$bin" critical --orders 1e-300 > c.csv 2> /dev/null || rc=$?
  ! grep -q -- '-nan' c.csv || fail "critical wrote -nan"
  grep -q ',nan,' c.csv || fail "critical --orders 1e-300 has no nan: $(cat c.csv)"
  for f in long.csv wide.csv; do ! grep -q -- '-nan' "$f" || fail "$f has -nan"; done
}

# Issue 17, item 6: modes and sweep give the same status to the same root.
case_modes_match_sweep() {
  local args omega
  for args in "--ax 3e-5 --Omega 10" "--Omega 1e12" "--Omega 400" "--base log-plate --Omega 1600"; do
    omega=${args##*--Omega }
    "$bin" modes $args > m.csv || true
    "$bin" sweep ${args%--Omega*} --omin "$omega" --omax "$omega" --format long -q > s.csv || true
    expect_eq "$(tail -n +2 m.csv | cut -d, -f6 | tr '\n' ' ')" \
      "$(tail -n +2 s.csv | cut -d, -f4 | tr '\n' ' ')" "modes and sweep statuses ($args)"
  done
}

case_plot_formats() {  # --plot FILE.png / .pdf: the SVG drawing, rendered; valid files, drawn on
  # check_png SVG PNG INK: chunks with valid CRCs, IHDR twice the SVG's size, the pixel data
  # exactly its size; with INK 1, the rows unfiltered and ink on over 1 % of the pixels
  check_png() {
    python3 - "$1" "$2" "$3" <<'PY' || fail "PNG $2"
import re, struct, sys, zlib
svg, png = open(sys.argv[1]).read(), open(sys.argv[2], "rb").read()
w_svg, h_svg = (float(x) for x in re.search(r'<svg[^>]* width="([0-9.]+)" height="([0-9.]+)"', svg).groups())
assert png[:8] == b"\x89PNG\r\n\x1a\n", "signature"
at, chunks = 8, []
while at < len(png):
    n, kind = struct.unpack(">I4s", png[at:at + 8])
    data, crc = png[at + 8:at + 8 + n], struct.unpack(">I", png[at + 8 + n:at + 12 + n])[0]
    assert zlib.crc32(kind + data) == crc, f"CRC of {kind}"
    chunks.append((kind, data))
    at += 12 + n
assert chunks[0][0] == b"IHDR" and chunks[-1][0] == b"IEND", "chunk order"
w, h, depth, colour = struct.unpack(">IIBB", chunks[0][1][:10])
assert (w, h) == (-(-2 * w_svg // 1), -(-2 * h_svg // 1)), f"size {w}x{h} for an SVG of {w_svg}x{h_svg}"
assert depth == 8 and colour in (2, 6), f"depth {depth}, colour type {colour}"
bpp = 3 if colour == 2 else 4
raw = zlib.decompress(b"".join(d for k, d in chunks if k == b"IDAT"))
stride = w * bpp
assert len(raw) == h * (stride + 1), "pixel data size"
prev, ink = bytearray(stride), 0
for y in range(h if sys.argv[3] == "1" else 0):
    f, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
    for i in range(stride):
        a = row[i - bpp] if i >= bpp else 0
        b, c = prev[i], (prev[i - bpp] if i >= bpp else 0)
        if f == 1: row[i] = (row[i] + a) & 255
        elif f == 2: row[i] = (row[i] + b) & 255
        elif f == 3: row[i] = (row[i] + (a + b) // 2) & 255
        elif f == 4:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        else: assert f == 0, f"filter {f}"
    ink += sum(1 for x in range(0, stride, bpp) if min(row[x:x + 3]) < 200)
    prev = row
assert sys.argv[3] != "1" or ink > 0.01 * w * h, f"only {ink} of {w * h} pixels drawn"
PY
  }
  # check_pdf SVG PDF: a PDF of one page whose MediaBox is the drawing's size in points
  check_pdf() {
    python3 - "$1" "$2" <<'PY' || fail "PDF $2"
import re, sys
svg, pdf = open(sys.argv[1]).read(), open(sys.argv[2], "rb").read()
w, h = (float(x) for x in re.search(r'<svg[^>]* width="([0-9.]+)" height="([0-9.]+)"', svg).groups())
assert pdf.startswith(b"%PDF-1.") and pdf.rstrip().endswith(b"%%EOF"), "header or trailer"
assert b"startxref" in pdf and pdf.count(b"/Type /Page\n") + pdf.count(b"/Type /Page ") >= 1, "structure"
box = [float(x) for x in re.search(rb"/MediaBox \[ *([0-9. ]+)\]", pdf).group(1).split()]
assert abs(box[2] - 0.75 * w) < 1 and abs(box[3] - 0.75 * h) < 1, f"MediaBox {box} for {w}x{h}"
PY
  }
  local runs=("sweep --omax 400" "compare --omax 300"
              "map --vary L --from 0.2 --to 1 --count 5 --omax 200 --step 5"
              "modes --Omega 100" "plate --base circular-plate --Omega 100 --branch 2")
  local ink=1  # counting ink unfilters every pixel in Python: on the first drawing only
  for args in "${runs[@]}"; do
    for format in svg png pdf; do
      # shellcheck disable=SC2086
      "$bin" $args --plot "d.$format" -o /dev/null || fail "$args --plot d.$format"
    done
    check_png d.svg d.png "$ink"
    check_pdf d.svg d.pdf
    rm -f d.svg d.png d.pdf
    ink=0
  done
  "$bin" sweep --omax 50 --plot UPPER.PNG -o /dev/null  # the extension in any case
  head -c 8 UPPER.PNG | od -An -c | grep -q "P   N   G" || fail "UPPER.PNG is no PNG"
  # no extension (a device): SVG, as before
  "$bin" sweep --omax 50 --plot /dev/stdout -o /dev/null > dev.out
  head -c 5 dev.out | grep -q '<?xml\|<svg' || fail "/dev/stdout did not get the SVG"
}

case_inset() {  # --inset: the window zoomed in a box, drawn from the data at the box's scale
  "$bin" sweep --inset 40:70:45:56 --plot i.svg -o i.csv
  python3 - i.svg i.csv <<'PY' || fail "inset"
import sys
from xml.dom import minidom
doc = minidom.parse(sys.argv[1])
rows = [l.split(",") for l in open(sys.argv[2]).read().splitlines()[1:]]
def rect(el):
    return [float(el.getAttribute(a)) for a in ("x", "y", "width", "height")]
clips = {c.getAttribute("id"): rect(c.getElementsByTagName("rect")[0])
         for c in doc.getElementsByTagName("clipPath")}
(l, t, w, h), (il, it, iw, ih) = clips["plot-area"], clips["inset-area"]
byclass = {}
for r in doc.getElementsByTagName("rect"):
    if r.hasAttribute("x"):  # not the background
        byclass.setdefault(r.getAttribute("class"), []).append(rect(r))
bx, by, bw, bh = byclass["inset-box"][0]
assert l <= bx and bx + bw <= l + w and t <= by and by + bh <= t + h, "box inside the plot"
assert bx <= il and il + iw <= bx + bw and by <= it and it + ih <= by + bh, "inner axes in the box"
# the window on the main axes: Omega 0..1600 over the width, omega 0..1000 (the fitted axis)
wx, wy, ww, wh = byclass["inset-window"][0]
near = lambda a, b, what: abs(a - b) < 0.05 or sys.exit(f"{what}: {a} != {b}")
near(wx, l + 40 / 1600 * w, "window x"); near(ww, 30 / 1600 * w, "window width")
near(wy, t + (1 - 56 / 1000) * h, "window y"); near(wh, 11 / 1000 * h, "window height")
assert not (wx < bx + bw and wx + ww > bx and wy < by + bh and wy + wh > by), "box covers window"
paths = [p for p in doc.getElementsByTagName("path") if "inset-branch" in p.getAttribute("class")]
assert len(paths) == 6, f"{len(paths)} inset branches"
# branch 2 at every grid point of 40..70: the CSV's value at the inner axes' scale
d = paths[1].getAttribute("d").replace("M", " ").replace("L", " ").split()
points = [tuple(map(float, p.split(","))) for p in d]
window = [r for r in rows if 40 <= float(r[0]) <= 70]
assert len(points) == len(window) == 31, f"{len(points)} points for {len(window)} rows"
for (px, py), r in zip(points, window):
    near(px, il + (float(r[0]) - 40) / 30 * iw, f"x at Omega {r[0]}")
    near(py, it + (1 - (float(r[2]) - 45) / 11) * ih, f"y at Omega {r[0]}")
PY
  # the compare plot takes it too, and the PNG renders it
  "$bin" compare --inset 0:200:20:80 --show-branches 1-4 --plot c.png -o /dev/null
  head -c 8 c.png | od -An -c | grep -q "P   N   G" || fail "compare --inset PNG"
}

case_beam_mass() {  # --rho-x/--rho-z/--n-branches: closed forms, limits, and the plot
  # 180 degrees, a vanishing spinner: one uniform cantilever of length H + L = 1.5 m. Bending
  # 1 + cos(l) cosh(l) = 0 (both planes), axial and torsional (2n - 1) pi c / (2 l)
  "$bin" sweep --omin 0 --omax 0 --junction-angle 180 --m 1e-20 --I0 1e-20 --I1 1e-20 \
    --rho-x 2700 --rho-z 2700 --n-branches 10 > c.csv
  expect_eq "$(head -n 1 c.csv)" "Omega,omega_1,omega_2,omega_3,omega_4,omega_5,omega_6,omega_7,omega_8,omega_9,omega_10,status" "header"
  python3 - c.csv <<'PY' || fail "not the cantilever's frequencies"
import csv, math, sys
row = list(csv.reader(open(sys.argv[1])))[1]
got = [float(x) for x in row[1:11]]
l, a, E, G, rho = 1.5, 0.02, 70e9, 26e9, 2700.0
A, I = math.pi * a * a, math.pi * a**4 / 4
exact = []
for n in range(1, 7):
    x = (n - 0.5) * math.pi
    for _ in range(50):  # Newton on cos x + 1 / cosh x
        x -= (math.cos(x) + 1 / math.cosh(x)) / (-math.sin(x) - math.tanh(x) / math.cosh(x))
    w = x * x / (l * l) * math.sqrt(E * I / (rho * A))
    exact += [w, w, (2 * n - 1) * math.pi / (2 * l) * math.sqrt(E / rho),
              (2 * n - 1) * math.pi / (2 * l) * math.sqrt(G / rho)]
exact.sort()
bad = [(k + 1, g, e) for k, (g, e) in enumerate(zip(got, exact)) if abs(g / e - 1) > 1e-9]
print(bad)
sys.exit(1 if bad or row[11] != "multiple" else 0)
PY
  # the parallel gyroscope, a vanishing spinner: the X-beam (H = 1 m) alone as a cantilever,
  # bending roots twice and axial ones, its twist left out (docs/equations.md §26.11)
  "$bin" sweep --model parallel --omin 0 --omax 0 --m 1e-20 --I0 1e-20 --I1 1e-20 \
    --rho-x 2700 --n-branches 9 > pc.csv
  python3 - pc.csv <<'PY' || fail "not the parallel cantilever's frequencies"
import csv, math, sys
row = list(csv.reader(open(sys.argv[1])))[1]
got = [float(x) for x in row[1:10]]
l, a, E, rho = 1.0, 0.02, 70e9, 2700.0
A, I = math.pi * a * a, math.pi * a**4 / 4
exact = []
for n in range(1, 7):
    x = (n - 0.5) * math.pi
    for _ in range(50):
        x -= (math.cos(x) + 1 / math.cosh(x)) / (-math.sin(x) - math.tanh(x) / math.cosh(x))
    w = x * x / (l * l) * math.sqrt(E * I / (rho * A))
    exact += [w, w, (2 * n - 1) * math.pi / (2 * l) * math.sqrt(E / rho)]
exact.sort()
bad = [(k + 1, g, e) for k, (g, e) in enumerate(zip(got, exact)) if abs(g / e - 1) > 1e-9]
print(bad)
sys.exit(1 if bad or row[10] != "multiple" else 0)
PY
  # --sensitivity with mass (docs/equations.md §26.12): the Omega column against the branch's
  # slope from Omega +- 0.1, rho-x against sweeps at rho-x +- 1 (the roots' 1e-12 and the steps'
  # truncation set the tolerances)
  "$bin" sweep --omin 100 --omax 100 --rho-x 2700 --rho-z 2700 --n-branches 8 \
    --sensitivity Omega,rho-x,m > sd.csv
  "$bin" sweep --omin 99.9 --omax 100.1 --step 0.2 --rho-x 2700 --rho-z 2700 --n-branches 8 > sw.csv
  "$bin" sweep --omin 100 --omax 100 --rho-x 2701 --rho-z 2700 --n-branches 8 > r1.csv
  "$bin" sweep --omin 100 --omax 100 --rho-x 2699 --rho-z 2700 --n-branches 8 > r0.csv
  mass_sensitivities 8 || fail "sensitivities with mass"
  # --refine with mass: the located 2-3 avoided crossing is a minimum of the gap written by sweep
  "$bin" sweep --omax 200 --rho-x 2700 --rho-z 2700 --refine -o /dev/null 2> cr.csv
  W=$(awk -F, '$1 == 2 && $8 == "avoided" {print $3}' cr.csv)
  [ -n "$W" ] || fail "no 2-3 avoided crossing with mass"
  for d in -0.01 0 0.01; do
    "$bin" sweep --omin "$(python3 -c "print($W + $d)")" --omax 1000 --step 1000 --rho-x 2700 \
      --rho-z 2700 | awk -F, 'NR == 2 {printf "%.17g\n", $4 - $3}'
  done > gaps.txt
  python3 - gaps.txt <<'PY' || fail "--refine with mass: not a minimum"
import sys
lo, mid, hi = (float(x) for x in open(sys.argv[1]))
assert mid < lo and mid < hi, (lo, mid, hi)
PY
  # compare with mass: the perpendicular and parallel gyroscopes' columns are their sweeps',
  # byte for byte (the parallel one without a Z-beam, so without its density)
  "$bin" compare --omax 300 --step 3 --rho-x 2700 --rho-z 7800 > cm.csv
  "$bin" sweep --omax 300 --step 3 --rho-x 2700 --rho-z 7800 | cut -d, -f2-7 > cm_perp.csv
  "$bin" sweep --omax 300 --step 3 --rho-x 2700 --model parallel | cut -d, -f2-6 > cm_par.csv
  cut -d, -f2-7 cm.csv | tail -n +2 | cmp -s - <(tail -n +2 cm_perp.csv) || fail "compare with mass: perpendicular"
  cut -d, -f8-12 cm.csv | tail -n +2 | cmp -s - <(tail -n +2 cm_par.csv) || fail "compare with mass: parallel"
  # Omega = 0, Table 1: mass lowers every frequency (Rayleigh's quotient); a vanishing density
  # gives the massless branches back
  "$bin" sweep --omax 400 --step 100 > m0.csv
  "$bin" sweep --omax 400 --step 100 --rho-x 2700 --rho-z 2700 > m1.csv
  "$bin" sweep --omax 400 --step 100 --rho-x 1e-9 --rho-z 3e-9 > m2.csv
  expect_eq "$(head -n 1 m1.csv)" "$wide_header" "default header with mass"
  python3 - m0.csv m1.csv m2.csv <<'PY' || fail "mass does not lower, or the limit differs"
import csv, sys
t = [list(csv.reader(open(f)))[1:] for f in sys.argv[1:]]
assert all(float(h) < float(l) for h, l in zip(t[1][0][1:7], t[0][0][1:7])), t[1][0]
for r0, r2 in zip(t[0], t[2]):
    assert all(abs(float(a) / float(b) - 1) < 1e-9 for a, b in zip(r2[1:7], r0[1:7])), r2
assert all(r[7] == "ok" for r in t[1] + t[2])
PY
  # massless, fewer branches: the first columns of the full sweep, byte for byte
  "$bin" sweep --omax 50 > all.csv
  "$bin" sweep --omax 50 --n-branches 3 > three.csv
  expect_eq "$(head -n 1 three.csv)" "Omega,omega_1,omega_2,omega_3,status" "three-branch header"
  cut -d, -f1-4,8 all.csv | tail -n +2 | cmp -s - <(tail -n +2 three.csv) || fail "--n-branches 3"
  "$bin" sweep --omax 50 --model parallel --n-branches 5 | cmp -s - <("$bin" sweep --omax 50 --model parallel) ||
    fail "--n-branches 5 of the parallel model"
  # long format: N rows per Omega; the plot: N paths told apart by colour and dash
  "$bin" sweep --omax 20 --step 10 --rho-x 2700 --rho-z 7800 --n-branches 12 --format long > l.csv
  expect_eq "$(tail -n +2 l.csv | wc -l)" 36 "long rows"
  "$bin" sweep --omax 200 --step 20 --rho-x 2700 --rho-z 2700 --n-branches 20 --plot p.svg -o /dev/null
  python3 - p.svg <<'PY' || fail "the plot of 20 branches"
import sys, xml.dom.minidom
doc = xml.dom.minidom.parse(sys.argv[1])
paths = [p for p in doc.getElementsByTagName("path") if p.getAttribute("class") == "branch"]
assert len(paths) == 20, len(paths)
styles = {(p.getAttribute("stroke"), p.getAttribute("stroke-dasharray")) for p in paths}
assert len(styles) == 20, "styles repeat"
title = doc.getElementsByTagName("title")[0].firstChild.data
assert title == "Perpendicular gyroscope, beams of 2700 and 2700 kg/m\u00b3, clamped base, L = 0.5 m", title
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
assert "branch 16" in texts and "branch 17" not in texts and "\u2026 and 4 more" in texts, texts
PY
  render p.svg
  # map over a density: at Omega = 0 every branch falls as the beams get heavier (Rayleigh), the
  # massless value first (to 1e-9 of the massless sweep), each value as sweep --rho-x gives it
  "$bin" map --vary rho-x --from 0 --to 8000 --count 5 --rho-z 2700 --omax 0 -o map.csv
  "$bin" sweep --omax 0 --rho-z 2700 --rho-x 4000 --format long | tail -n +2 > s4000.csv
  awk -F, '$1 == 4000' map.csv | cut -d, -f2- | cmp -s - s4000.csv || fail "map at rho-x 4000"
  "$bin" map --vary rho-z --from 0 --to 0 --count 1 --omax 0 -o z0.csv
  "$bin" sweep --omax 0 --format long | tail -n +2 > massless.csv
  python3 - map.csv z0.csv massless.csv <<'PY' || fail "map over the density"
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))[1:]
by = {}
for r in rows:
    by.setdefault(int(r[2]), []).append((float(r[0]), float(r[3])))
assert len(by) == 6 and all(len(v) == 5 for v in by.values())
for k, v in by.items():
    assert all(b[1] < a[1] for a, b in zip(v, v[1:])), (k, v)  # heavier, lower
z0 = [float(r[3]) for r in list(csv.reader(open(sys.argv[2])))[1:]]
ml = [float(r[2]) for r in list(csv.reader(open(sys.argv[3])))]
assert len(z0) == len(ml) == 6 and all(abs(a / b - 1) < 1e-9 for a, b in zip(z0, ml)), (z0, ml)
PY
  # compare --bases with mass: each base's columns are that base's sweep with mass
  "$bin" compare --bases clamped,log-plate --rho-x 2700 --rho-z 7800 --omax 100 --step 20 > cb.csv
  "$bin" sweep --rho-x 2700 --rho-z 7800 --omax 100 --step 20 > s1.csv
  "$bin" sweep --base log-plate --rho-x 2700 --rho-z 7800 --omax 100 --step 20 > s2.csv
  cut -d, -f1-7,14 cb.csv | tail -n +2 | cmp -s - <(tail -n +2 s1.csv) || fail "compare --bases, clamped"
  cut -d, -f1,8-13,15 cb.csv | tail -n +2 | cmp -s - <(tail -n +2 s2.csv) || fail "compare --bases, log-plate"
  # the densities are parameters like any other: params writes them, --config reads them back
  "$bin" params --rho-x 2700 > pa.ini
  grep -q '^rho-x = 2700 ' pa.ini || fail "params: $(grep rho pa.ini)"
  "$bin" sweep --omax 0 --config pa.ini --n-branches 8 | tail -n 1 > r1.csv
  "$bin" sweep --omax 0 --rho-x 2700 --n-branches 8 | tail -n 1 > r2.csv
  cmp -s r1.csv r2.csv || fail "params round trip"
  # --whirl: nearly massless beams give the massless labels; at rest every orbit is flat
  "$bin" sweep --rho-x 1e-6 --rho-z 1e-6 --whirl --omin 50 --omax 1600 --step 50 > wl.csv
  "$bin" sweep --whirl --omin 50 --omax 1600 --step 50 > w0.csv
  cmp -s <(cut -d, -f9-14 wl.csv) <(cut -d, -f9-14 w0.csv) ||
    fail "whirl with rho 1e-6 differs from the massless labels"
  "$bin" sweep --rho-x 2700 --rho-z 2700 --n-branches 8 --whirl --omax 0 > wh.csv
  expect_eq "$(head -n 1 wh.csv | cut -d, -f11-)" \
    "whirl_1,whirl_2,whirl_3,whirl_4,whirl_5,whirl_6,whirl_7,whirl_8" "whirl columns with mass"
  expect_eq "$(tail -n 1 wh.csv | cut -d, -f11- | tr ',' '\n' | sort -u)" linear "whirl at rest"
  # modes with mass: the N lowest roots' modes, on the sweep's roots, and the massless modes'
  # labels as rho -> 0 (modes_mass: their values and the fields' plot)
  "$bin" modes --Omega 300 --rho-x 2700 --rho-z 2700 --n-branches 8 > mm.csv
  expect_eq "$(head -n 1 mm.csv)" "$("$bin" modes --Omega 300 | head -n 1)" "modes header"
  expect_eq "$(tail -n +2 mm.csv | wc -l)" 8 "modes rows with mass"
  "$bin" sweep --rho-x 2700 --rho-z 2700 --n-branches 8 --omin 300 --omax 300 --whirl > ms.csv
  expect_eq "$(tail -n +2 mm.csv | cut -d, -f2 | tr '\n' ,)" "$(tail -n 1 ms.csv | cut -d, -f2-9)," \
    "modes' omega with mass is the sweep's"
  expect_eq "$(tail -n +2 mm.csv | cut -d, -f3 | tr '\n' ,)" "$(tail -n 1 ms.csv | cut -d, -f11-18)," \
    "modes' whirl with mass is the sweep's"
  "$bin" modes --Omega 300 --rho-x 1e-6 --rho-z 1e-6 > ml.csv
  "$bin" modes --Omega 300 > m0.csv
  paste -d, <(cut -d, -f1,3 ml.csv) <(cut -d, -f1,3 m0.csv) | tail -n +2 |
    awk -F, '$1 != $3 || $2 != $4 { bad = 1 } END { exit bad }' ||
    fail "modes with rho 1e-6: whirl differs from the massless modes"
  # the parallel gyroscope on a beam with mass: --whirl labels its modes' whirl, and as
  # rho -> 0 the massless parallel labels
  "$bin" sweep --model parallel --rho-x 2700 --n-branches 7 --omin 300 --omax 300 --whirl > pw.csv
  "$bin" modes --model parallel --rho-x 2700 --n-branches 7 --Omega 300 > pm.csv
  expect_eq "$(tail -n +2 pm.csv | cut -d, -f3 | tr '\n' ,)" "$(tail -n 1 pw.csv | cut -d, -f10-16)," \
    "parallel modes' whirl with mass is the sweep's"
  "$bin" sweep --model parallel --rho-x 1e-6 --whirl --omin 50 --omax 1600 --step 50 > pl.csv
  "$bin" sweep --model parallel --whirl --omin 50 --omax 1600 --step 50 > p0.csv
  cmp -s <(cut -d, -f8-12 pl.csv) <(cut -d, -f8-12 p0.csv) ||
    fail "parallel whirl with rho 1e-6 differs from the massless labels"
}

case_units() {  # --units hz|rpm: every Omega and omega converted, columns suffixed, axes named
  python3 - "$bin" <<'PY' || fail "--units"
import csv, io, math, subprocess, sys
tool = sys.argv[1]
def run(*args):
    return list(csv.reader(io.StringIO(subprocess.run([tool, *args], check=True,
                capture_output=True, text=True).stdout)))
f = {"hz": 1 / (2 * math.pi), "rpm": 60 / (2 * math.pi)}
def same(a, b, scale, what):  # a in the unit, b in rad/s: equal to 2 ulps
    for x, y in zip(a, b):
        if x in ("nan",) or y in ("nan",):
            assert x == y, what
            continue
        x, y = float(x), float(y) * scale
        assert abs(x - y) <= 4e-16 * abs(y), (what, x, y)
commands = [
    (["sweep", "--omax", "300", "--step", "7", "--sensitivity", "Omega,L"], None),
    (["sweep", "--omax", "300", "--step", "7", "--format", "long"], None),
    (["compare", "--omax", "200", "--step", "10"], None),
    (["map", "--vary", "L", "--from", "0.1", "--to", "0.4", "--count", "3", "--omax", "100", "--step", "50"], None),
    (["critical", "--orders", "1,3"], None),
    (["modes", "--Omega", "120"], None),
    (["sweep", "--omax", "50", "--step", "25", "--rho-x", "2700", "--n-branches", "8"], None),
]
for unit, scale in f.items():
    for args, _ in commands:
        ref, got = run(*args), run(*args, "--units", unit)
        assert len(ref) == len(got), args
        for name_r, name_g in zip(ref[0], got[0]):
            converted = name_r in ("Omega", "omega") or name_r.startswith("omega_") or \
                ("_omega_" in name_r) or (name_r.startswith("domega") and not name_r.endswith("dOmega"))
            assert name_g == (name_r + "_" + unit if converted else name_r), (args, name_r, name_g)
            j = ref[0].index(name_r)
            col_r, col_g = [r[j] for r in ref[1:]], [r[j] for r in got[1:]]
            if converted:
                same(col_g, col_r, scale, (args, name_r))
            else:
                assert col_g == col_r, (args, name_r)
    # asymptotes: the precession's c/Omega takes f^2, a locked tilt f, the nutation slope none
    ref, got = run("asymptotes", "-q"), run("asymptotes", "-q", "--units", unit)
    assert got[0] == ["branch", "asymptote", "coefficient_" + unit, "correction_" + unit], got[0]
    for r, g in zip(ref[1:], got[1:]):
        power = {"precession": 2, "locked": 1, "nutation": 0}[r[1]]
        same([g[2]], [r[2]], scale ** power, ("coefficient", r))
        same([g[3]], [r[3]], scale ** 2, ("correction", r))
    # the precession asymptote in the unit still predicts the sweep's branch 1 in the unit
    Om = 5000.0
    s = run("sweep", "--omin", str(Om), "--omax", str(Om), "--units", unit)[1]
    c = float(got[1][2])
    assert abs(c / (Om * scale) / float(s[1]) - 1) < 1e-3, (c, s)
PY
  "$bin" sweep --omax 100 --crossings r.csv -o /dev/null
  "$bin" sweep --omax 100 --crossings h.csv --units hz -o /dev/null
  expect_eq "$(head -n 1 h.csv)" "lower_branch,upper_branch,Omega_hz,Omega_error_hz,gap_hz,omega_lower_hz,omega_upper_hz,kind,status" "crossings header"
  paste -d, r.csv h.csv | tail -n +2 | awk -F, '{ for (k = 3; k <= 7; ++k) { d = $k / (2 * 3.141592653589793) - $(k + 9)
      if (d < 0) d = -d; if (d > 1e-12 * ($k + 1)) exit 1 } }' || fail "crossings in Hz"
  # the plot: axes in the unit, ranges read in it, ticks over the converted data
  "$bin" sweep --omax 1600 --units rpm --omega-range 0:3000 --inset 300:600:400:560 --plot p.svg -o p.csv
  svg_texts p.svg > t.txt
  grep -qx "gyricity Ω \[rpm\]" t.txt || fail "x axis: $(grep gyricity t.txt)"
  grep -qx "eigenfrequency ω \[rpm\]" t.txt || fail "y axis"
  # --omega-range 0:3000 in rpm: its ticks, not the fitted 0 to 8000 rpm; the x ticks to 15000
  grep -qx 3000 t.txt && ! grep -qx 8000 t.txt && grep -qx 15000 t.txt || fail "ticks in rpm"
  render p.svg
  "$bin" map --vary L --from 0.1 --to 0.4 --count 3 --omax 100 --step 50 --units hz --plot m.svg -o /dev/null
  svg_texts m.svg > m.txt
  grep -qx "gyricity Ω \[Hz\]" m.txt || fail "map axis"
  grep -qx "ω₁ \[Hz\]" m.txt || fail "map colour bar"
  "$bin" modes --Omega 120 --branch 2 --units rpm --plot mo.svg -o /dev/null
  svg_texts mo.svg > mo.txt
  grep -q "^branch 2: [0-9.]* rpm" mo.txt || fail "modes caption"
  grep -q "Ω = 1145.92 rpm" mo.txt || fail "modes title: $(head -n 1 mo.txt)"
}

case_meta() {  # --meta FILE.json: the command line, params' values and springs, grid, outputs
  "$bin" sweep --base square-plate --side 2.5 --L 0.3 --Iz 3 --omax 40 --step 0.5 --units rpm \
    -o s.csv --plot s.svg --meta s.json -q
  "$bin" params --base square-plate --side 2.5 --L 0.3 --Iz 3 > p.ini
  local rc=0
  "$bin" sweep --omin 1e200 --omax 1e200 -o bad.csv --meta bad.json 2> /dev/null || rc=$?
  expect_eq "$rc" 3 "incomplete run"
  "$bin" compare --omax 20 --meta c.json -q > c.csv
  python3 - "$("$bin" --version)" <<'PY' || fail "meta contents"
import datetime, json, re, sys
m = json.load(open("s.json"))
assert m["command_line"] == ["perpgyro", "sweep", "--base", "square-plate", "--side", "2.5",
    "--L", "0.3", "--Iz", "3", "--omax", "40", "--step", "0.5", "--units", "rpm", "-o", "s.csv",
    "--plot", "s.svg", "--meta", "s.json", "-q"], m["command_line"]
assert "perpgyro " + m["perpgyro"] == sys.argv[1], (m["perpgyro"], sys.argv[1])
assert m["model"] == "perpendicular" and m["base"] == "square-plate" and m["units"] == "rpm"
rows = open("s.csv").read().splitlines()
assert m["grid"] == {"omin": 0, "omax": 40, "step": 0.5, "points": len(rows) - 1, "unit": "rad/s"}, m["grid"]
assert m["outputs"] == {"output": "s.csv", "plot": "s.svg"} and m["exit_status"] == 0
when = datetime.datetime.strptime(m["date"], "%Y-%m-%dT%H:%M:%SZ").replace(tzinfo=datetime.timezone.utc)
assert abs((datetime.datetime.now(datetime.timezone.utc) - when).total_seconds()) < 600, when
# every value params prints (given or, commented, the unset rule's), and its springs
ini, springs = {}, {}
for line in open("p.ini"):
    g = re.match(r"^#? *([A-Za-z][A-Za-z0-9-]*) = (\S+)", line)
    if g and g.group(1) not in ("model", "base", "omin", "omax", "step"):
        ini[g.group(1)] = float(g.group(2))
    g = re.match(r"^#   (k_\w+) = (\S+) .*\(estimated error (\S+)\)", line)
    if g:
        springs[g.group(1)] = (float(g.group(2)), float(g.group(3)))
assert ini == m["parameters"], (ini, m["parameters"])
assert m["unset"] == {}, m["unset"]  # --side and --Iz set every optional one
for k, (value, error) in springs.items():
    assert m["springs"][k] == value, k
    assert abs(m["springs"]["error_" + k] / error - 1) < 0.05, k  # params prints 2 digits
assert m["springs"]["status"] == "ok" and len(springs) == 3
b = json.load(open("bad.json"))
assert b["exit_status"] == 3 and b["springs"] is None and b["unset"] == {"Iz": "follows I1", "side-y": "2R", "side-z": "2R"}
c = json.load(open("c.json"))
assert c["model"] is None and c["outputs"] == {"output": "-", "plot": None}
PY
  # every command that writes data takes it; a failed run leaves none
  "$bin" map --vary L --from 0.1 --to 0.2 --count 2 --omax 10 -o /dev/null --meta m.json
  "$bin" critical --orders 1 -o /dev/null --meta k.json
  "$bin" asymptotes -q -o /dev/null --meta a.json
  "$bin" modes --Omega 10 -o /dev/null --meta mo.json
  "$bin" plate --base circular-plate --branch 1 --Omega 10 --plot pl.svg --meta pl.json
  for f in m k a mo pl; do python3 -c 'import json, sys; json.load(open(sys.argv[1]))' $f.json || fail "$f.json"; done
  expect_eq "$(python3 -c 'import json; print(json.load(open("pl.json"))["outputs"]["output"])')" None "plate without -o"
  ! "$bin" sweep --L -1 --meta x.json 2> /dev/null || fail "bad input ran"
  "$bin" sweep --omax 1 --meta x.json > /dev/full 2> /dev/null && fail "a full disk passed"
  [ ! -e x.json ] || fail "a failed run left its meta file"
}

case_manual() {  # --man and --bash-completion: every command and option, rendered, installed
  local build
  build=$(cd "$(dirname "$bin")/../.." && pwd)
  "$bin" --man > perpgyro.1
  "$bin" --bash-completion > perpgyro.bash
  cmp -s perpgyro.1 "$(dirname "$bin")/perpgyro.1" || fail "the built man page is not --man's"
  cmp -s perpgyro.bash "$(dirname "$bin")/perpgyro.bash" || fail "the built completion differs"
  if command -v groff > /dev/null; then
    groff -man -Tutf8 -ww -z perpgyro.1 2> groff.txt
    [ ! -s groff.txt ] || fail "groff warns: $(head -n 3 groff.txt)"
  fi
  # every option of every command's --help is in its man section and its completion list
  for c in $("$bin" --help | sed -n '/^Commands:/,/^$/s/^  \([a-z]*\) .*/\1/p'); do
    "$bin" "$c" --help | sed -n 's/^  \(-[a-z] \[ \)\{0,1\}--\([A-Za-z0-9-]*\).*/\2/p' | sort -u > help.txt
    [ "$(wc -l < help.txt)" -ge 6 ] || fail "$c: too few options in its help"
    awk -v c="$c" '$0 == ".SS " c { on = 1; next } /^\.S[SH] / { on = 0 }
      on && /^\\fB\\-\\-/ { sub(/^\\fB\\-\\-/, ""); sub(/\\fR.*/, ""); gsub(/\\-/, "-"); print }' \
      perpgyro.1 | sort -u > man.txt
    cmp -s help.txt man.txt || fail "$c: man options differ from --help: $(diff help.txt man.txt | head -n 4)"
    bash -c 'source ./perpgyro.bash; COMP_WORDS=(perpgyro "$1" --); COMP_CWORD=2; _perpgyro
      printf "%s\n" "${COMPREPLY[@]}"' _ "$c" | sed 's/^--//' | sort -u > comp.txt
    cmp -s help.txt comp.txt || fail "$c: completion differs from --help: $(diff help.txt comp.txt | head -n 4)"
  done
  complete_words() {  # the completions of a command line whose last word is being typed
    bash -c 'source ./perpgyro.bash; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _perpgyro
      printf "%s " "${COMPREPLY[@]}"' _ "$@"
  }
  expect_eq "$(complete_words perpgyro sw)" "sweep " "command"
  expect_eq "$(complete_words perpgyro help m)" "map modes " "help's command"
  expect_eq "$(complete_words perpgyro sweep --base c)" "clamped circular-plate " "--base"
  expect_eq "$(complete_words perpgyro map --model p)" "perpendicular parallel " "--model"
  expect_eq "$(complete_words perpgyro sweep --format "")" "wide long " "--format"
  expect_eq "$(complete_words perpgyro critical --units "")" "rad/s hz rpm " "--units"
  expect_eq "$(complete_words perpgyro sweep --n-b)" "--n-branches " "an option"
  # cmake --install puts both where man and bash-completion look
  cmake --install "$build" --prefix "$PWD/prefix" > /dev/null
  cmp -s prefix/share/man/man1/perpgyro.1 perpgyro.1 || fail "installed man page"
  cmp -s prefix/share/bash-completion/completions/perpgyro perpgyro.bash || fail "installed completion"
  if command -v man > /dev/null; then
    MANWIDTH=80 man -l prefix/share/man/man1/perpgyro.1 > man.txt 2> /dev/null
    grep -q "^       --units NAME" man.txt || fail "man does not render --units"
  fi
  ! "$bin" --man extra 2> err.txt || fail "--man took an argument"
  grep -q "unexpected argument 'extra' after '--man'" err.txt || fail "--man extra: $(cat err.txt)"
}

case_plot_overlay() {  # plot A.csv B.csv: the files' branches as sweep --plot draws them
  "$bin" sweep --L 0.5 -o a.csv --meta a.json --plot a.svg -q
  "$bin" sweep --L 0.1 -o b.csv --meta b.json -q
  "$bin" sweep --L 0.5 --format long -o al.csv -q
  "$bin" sweep --units hz -o h.csv --plot h.svg -q
  "$bin" compare --omax 800 -o c.csv -q
  "$bin" plot a.csv --plot pa.svg
  "$bin" plot al.csv --plot pl.svg
  "$bin" plot h.csv --plot ph.svg
  "$bin" plot a.csv b.csv --plot ab.svg --omega-range 0:1000 --inset 40:70:45:56
  "$bin" plot c.csv --plot pc.svg
  cp a.csv x.csv && cp b.csv y.csv  # no meta files: the names
  "$bin" plot x.csv y.csv --plot xy.svg
  "$bin" plot x.csv y.csv --labels "first,second" --plot lab.png
  head -c 8 lab.png | od -An -c | grep -q "P   N   G" || fail "PNG"
  python3 - <<'PY' || fail "the overlays"
import xml.dom.minidom
def doc(name):
    return xml.dom.minidom.parse(name)
def paths(name):
    return [p.getAttribute("d") for p in doc(name).getElementsByTagName("path")
            if p.getAttribute("class") == "branch"]
def texts(name):
    return [t.firstChild.data for t in doc(name).getElementsByTagName("text") if t.firstChild]
def points(d):
    return [tuple(map(float, p.split(","))) for p in d.replace("M", " ").replace("L", " ").split()]
# one file: exactly the branches sweep --plot drew from the same numbers, wide or long
assert paths("pa.svg") == paths("a.svg") and len(paths("a.svg")) == 6
assert paths("pl.svg") == paths("a.svg")
# a file in Hz: the sweep's Hz plot, to the last printed digit of the page (0.1), its axes
assert len(paths("ph.svg")) == len(paths("h.svg")) == 6
for p, q in zip(paths("ph.svg"), paths("h.svg")):
    assert len(points(p)) == len(points(q)) > 1000
    assert all(abs(x - u) < 0.11 and abs(y - v) < 0.11 for (x, y), (u, v) in zip(points(p), points(q)))
assert "gyricity \u03a9 [Hz]" in texts("ph.svg")
# two files: 12 branches, one entry each, named by the parameter their meta files differ in
t = texts("ab.svg")
assert len(paths("ab.svg")) == 12 and "L = 0.5 m" in t and "L = 0.1 m" in t, t
assert "1000" in t and "5000" not in t  # --omega-range
assert sum("inset-branch" in p.getAttribute("class") for p in doc("ab.svg").getElementsByTagName("path")) == 12
# compare's two models: 11 branches, named
assert len(paths("pc.svg")) == 11 and "c perpendicular" in texts("pc.svg") and "c parallel" in texts("pc.svg")
assert "x" in texts("xy.svg") and "y" in texts("xy.svg")
PY
  render ab.svg
  # other grids and units: each file over its own Omega range, on its own polyline
  "$bin" sweep --omax 100 --step 5 -o short.csv -q
  "$bin" plot a.csv short.csv --plot as.svg
  "$bin" plot h.csv a.csv --plot ha.svg
  python3 - <<'PY' || fail "overlays of other grids and units"
import bisect, xml.dom.minidom
def paths(name):
    return [p.getAttribute("d") for p in xml.dom.minidom.parse(name).getElementsByTagName("path")
            if p.getAttribute("class") == "branch"]
def points(d):
    return [tuple(map(float, p.split(","))) for p in d.replace("M", " ").replace("L", " ").split()]
# short.csv ends at Omega = 100 of a.csv's 1600, both from 0: a sixteenth of the width
p = paths("as.svg")
assert len(p) == 12
for long_, short in zip(p[:6], p[6:]):
    a, b = points(long_), points(short)
    wa, wb = a[-1][0] - a[0][0], b[-1][0] - b[0][0]
    assert abs(a[0][0] - b[0][0]) < 0.11 and abs(wb - wa / 16) < 0.2, (wa, wb)
# a.csv (rad/s) drawn in h.csv's Hz: every point on h.csv's polyline, to the page's 0.1
p = paths("ha.svg")
assert len(p) == 12
for hz, rad in zip(p[:6], p[6:]):
    h = sorted(points(hz))
    xs = [x for x, _ in h]
    for x, y in points(rad):
        i = bisect.bisect_left(xs, x - 0.11)
        assert any(abs(u - x) < 0.11 and abs(v - y) < 0.11 for u, v in h[i:i + 8]), (x, y)
PY
  render as.svg
  # tables of sweep or compare, Omega increasing
  local rc=0
  { cat short.csv; tail -n 1 short.csv; } > twice.csv
  "$bin" plot a.csv twice.csv --plot z.svg 2> e1.txt || rc=$?
  expect_eq "$rc" 2 "Omega not increasing"
  grep -q "twice.csv: Omega does not increase at 100" e1.txt || fail "message: $(cat e1.txt)"
  [ ! -e z.svg ] || fail "a refused plot was written"
}

case_parallel_mass() {  # the parallel gyroscope on a beam with mass: asymptotes, slopes, crossings
  local rho=(--model parallel --rho-x 2700)
  "$bin" asymptotes -q "${rho[@]}" > a.csv
  expect_eq "$(tail -n +2 a.csv | cut -d, -f1,2 | tr '\n' ' ')" \
    "1,precession 2,locked 3,locked 4,locked 5,locked ,nutation " "asymptote rows"
  # against the solver at Omega = 1e5 and 2e5 (a double locked frequency splits by O(1/Omega),
  # its correction nan), and the massless tool as rho -> 0
  "$bin" sweep "${rho[@]}" --omin 1e5 --omax 2e5 --step 1e5 --n-branches 5 > s.csv
  "$bin" asymptotes -q --model parallel > m0.csv
  "$bin" asymptotes -q --model parallel --rho-x 1e-6 > m6.csv
  python3 - a.csv s.csv m0.csv m6.csv <<'PY' || fail "parallel asymptotes with mass"
import csv, math, sys
a, s, m0, m6 = (list(csv.reader(open(f))) for f in sys.argv[1:])
for row in s[1:]:
    Om = float(row[0])
    for k in range(5):
        lead = float(a[1][2]) / Om if k == 0 else float(a[k + 1][2])
        e = float(row[1 + k]) / lead - 1
        corr = float(a[k + 1][3])
        if math.isnan(corr):
            assert 1e-9 < abs(e) < 1e3 / Om, (k, e)  # O(1/Omega)
        else:
            assert abs(e) < 2 * abs(corr) / Om**2 + 1e-11, (k, e)
            assert abs(float(row[1 + k]) / (lead * (1 + corr / Om**2)) - 1) < 1e-11, (k, e)
for k in range(1, 5):  # precession and the three massless locked frequencies
    assert abs(float(m6[k][2]) / float(m0[k][2]) - 1) < 1e-9, k
    assert m0[k][3] == m6[k][3] == "nan" or abs(float(m6[k][3]) - float(m0[k][3])) <= \
        1e-6 * abs(float(m0[k][3])) + 1e-9, k
PY
  # the Campbell plot takes them, and the CSV is unchanged
  "$bin" sweep "${rho[@]}" --omax 1600 --step 100 --asymptotes --plot p.svg > with.csv
  "$bin" sweep "${rho[@]}" --omax 1600 --step 100 > without.csv
  cmp -s with.csv without.csv || fail "--asymptotes changed the parallel CSV"
  grep -q 'class="overlay"' p.svg || fail "no asymptotes drawn"
  # the title: no L, the parallel gyroscope has no Z-beam
  grep -q '<title>Parallel gyroscope, a beam of 2700 kg/m³, clamped base</title>' p.svg ||
    fail "title: $(grep -o '<title>[^<]*' p.svg)"
  # --sensitivity: Omega against the slope of Omega +- 0.1, rho-x against rho-x +- 1, and the
  # massless parallel columns as rho -> 0
  "$bin" sweep "${rho[@]}" --omin 100 --omax 100 --n-branches 7 --sensitivity Omega,rho-x,H > sd.csv
  "$bin" sweep "${rho[@]}" --omin 99.9 --omax 100.1 --step 0.2 --n-branches 7 > sw.csv
  "$bin" sweep --model parallel --rho-x 2701 --omin 100 --omax 100 --n-branches 7 > r1.csv
  "$bin" sweep --model parallel --rho-x 2699 --omin 100 --omax 100 --n-branches 7 > r0.csv
  "$bin" sweep --model parallel --rho-x 1e-6 --omin 100 --omax 100 --sensitivity Omega,H,m > l6.csv
  "$bin" sweep --model parallel --omin 100 --omax 100 --sensitivity Omega,H,m > l0.csv
  mass_sensitivities 7 || fail "parallel sensitivities with mass"
  python3 - l6.csv l0.csv <<'PY' || fail "parallel sensitivities as rho -> 0"
import csv, sys
l6, l0 = (list(csv.DictReader(open(f))) for f in sys.argv[1:])
for key in l0[0]:
    if key.startswith("domega_"):
        a, b = float(l6[0][key]), float(l0[0][key])
        assert abs(a - b) <= 1e-7 * abs(b) + 1e-9, (key, a, b)
PY
  # --crossings: the massless report as rho -> 0 (kinds, branches, Omega to 1e-6)
  "$bin" sweep --model parallel --rho-x 1e-6 --omax 600 --step 3 -q --crossings c6.csv -o /dev/null
  "$bin" sweep --model parallel --omax 600 --step 3 -q --crossings c0.csv -o /dev/null
  python3 - c6.csv c0.csv <<'PY' || fail "parallel crossings with mass"
import csv, sys
c6, c0 = (list(csv.DictReader(open(f))) for f in sys.argv[1:])
assert len(c6) == len(c0) > 0, (len(c6), len(c0))
for a, b in zip(c6, c0):
    assert (a["lower_branch"], a["kind"]) == (b["lower_branch"], b["kind"]), (a, b)
    assert abs(float(a["Omega"]) - float(b["Omega"])) < 1e-6, (a, b)
PY
  # a heavy beam: the nutation crosses the axial mode exactly, where both roots meet
  "$bin" sweep --model parallel --rho-x 7800 --base circular-plate --n-branches 8 --omax 600 \
    --step 3 -q --crossings ch.csv -o /dev/null
  python3 - ch.csv <<'PY' || fail "parallel crossing with a heavy beam"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["kind"] == "crossing" and float(r["Omega"]) > 0]
assert rows, "no crossing at Omega > 0"
for r in rows:
    assert float(r["gap"]) <= 1e-12 * float(r["omega_upper"]), r
PY
}

"case_$name"
