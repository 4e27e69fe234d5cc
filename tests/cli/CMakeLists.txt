# CLI tests: every one runs the real perpgyro binary, but cli_shortest (the CSV number format).
find_program(BASH bash REQUIRED)
set(cli $<TARGET_FILE:perpgyro_cli>)

# Values: the binary's CSV parsed back and compared with the library's own solve.
add_executable(cli_values cli_values.cpp)
target_link_libraries(cli_values PRIVATE perpgyro_test_main)
target_compile_definitions(cli_values PRIVATE PERPGYRO_CLI="${cli}")
perpgyro_warnings(cli_values)
add_dependencies(cli_values perpgyro_cli)
catch_discover_tests(cli_values TEST_PREFIX "cli_values: ")

# Good input, one test per case in cases.sh.
foreach(case header_rows decimal_step long_format output_file config_precedence table1
             params_roundtrip threads svg help_version help_width incomplete model_parallel
             model_ex_ctbc
             compare_csv compare_svg square_plate compare_bases critical critical_mass critical_disc
             asymptotes asymptotes_mass sweep_campbell sweep_sensitivity refine map_csv map_svg plot_style progress
             beam_mass units meta manual plot_overlay parallel_mass)
  add_test(NAME cli.${case}
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cases.sh ${cli} ${PROJECT_SOURCE_DIR}
                   ${case})
endforeach()

# cli.progress needs a pseudo-terminal; without one it exits 77, reported as skipped.
set_tests_properties(cli.progress PROPERTIES SKIP_RETURN_CODE 77)

# Bad input: exit code 2, one line on stderr containing the expected text, nothing on stdout,
# existing output files untouched (bad_input.sh). @SRC@ stands for the source directory. The
# expected text must not contain ';' (CMake's list separator).
function(cli_bad name expect)
  add_test(NAME cli.bad.${name}
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh ${cli} ${PROJECT_SOURCE_DIR}
                   ${expect} ${ARGN})
endfunction()
set(data @SRC@/tests/cli/data)
cli_bad(non_numeric "--H (X-beam length [m]) must be a finite number, got 'abc'" sweep --H abc)
cli_bad(trailing_garbage "--L" sweep --L 0.5m)
cli_bad(empty_value "--ax" sweep --ax=)
cli_bad(non_numeric_threads "--threads" sweep --threads two)
cli_bad(negative_threads "--threads" sweep --threads -1)
cli_bad(zero_size "--ax (X-beam radius [m]) must be > 0, got 0" sweep --ax 0)
cli_bad(negative_size "--L (Z-beam length [m]) must be > 0, got -0.5" sweep --L -0.5)
cli_bad(negative_plate_size "--thickness" sweep --thickness -0.01)
cli_bad(zero_radius_plate "--R" sweep --base log-plate --R 0)
cli_bad(zero_modulus "--Gx" sweep --Gx 0)
cli_bad(negative_modulus "--Ez" sweep --Ez -70e9)
cli_bad(negative_plate_modulus "--Ep" sweep --Ep -1)
cli_bad(zero_mass "--m" sweep --m 0)
cli_bad(zero_inertia "--I0" sweep --I0 0)
cli_bad(negative_spin_inertia "--I1" sweep --I1 -2)
cli_bad(zero_torsional_inertia "--Iz" sweep --Iz 0)
cli_bad(ax_at_R_log_plate "--ax (X-beam radius [m]) must be < --R (1) on a log-plate base"
        sweep --base log-plate --ax 1)
cli_bad(ax_above_R_circular_plate "--ax (X-beam radius [m]) must be < --R (0.4)"
        sweep --base circular-plate --ax 0.5 --R 0.4)
cli_bad(nu_at_half "--nu (plate Poisson ratio [-]) must be in (-1, 0.5), got 0.5" sweep --nu 0.5)
cli_bad(nu_at_minus_one "--nu (plate Poisson ratio [-]) must be in (-1, 0.5)" sweep --nu -1)
cli_bad(nan "--Ep (plate Young's modulus [Pa]) must be a finite number" sweep --Ep nan)
cli_bad(inf "--omax" sweep --omax inf)
cli_bad(minus_inf "--H" sweep --H -inf)
cli_bad(overflow "--Ex" sweep --Ex 1e400)
cli_bad(omax_below_omin "--omax must be >= --omin (10), got 5" sweep --omin 10 --omax 5)
cli_bad(zero_step "--step must be > 0, got 0" sweep --step 0)
cli_bad(negative_step "--step must be > 0, got -1" sweep --step -1)
cli_bad(too_many_points "--step 1e-06 gives more than 1e8 grid points"
        sweep --omax 1000 --step 1e-6)
cli_bad(unknown_model "--model must be perpendicular|ex-ctbc|parallel, got 'twin'"
        sweep --model twin)
cli_bad(misspelt_model "did you mean 'parallel'?" sweep --model paralel)
cli_bad(misspelt_model_params "did you mean 'ex-ctbc'?" params --model ex_ctbc)
cli_bad(compare_has_no_model "unknown option '--model'" compare --model parallel)
cli_bad(compare_bad_value "--L (Z-beam length [m]) must be > 0" compare --L -1)
cli_bad(compare_bad_base "did you mean 'log-plate'?" compare --base log)
cli_bad(compare_unwritable "--output: cannot write 'no-such-dir/x.csv'"
        compare -o no-such-dir/x.csv --plot out.svg)
cli_bad(compare_plot_is_output "--plot and --output name the same file"
        compare -o out.csv --plot out.csv)
cli_bad(unknown_base "did you mean 'circular-plate'?" sweep --base circular)
cli_bad(unknown_format "did you mean 'wide'?" sweep --format wdie)
cli_bad(unknown_option "did you mean '--thickness'?" sweep --thicknes 0.01)
cli_bad(unknown_short_option "unknown option '-x'" sweep -x)
cli_bad(output_option_on_params "unknown option '--plot'" params --plot p.svg)
cli_bad(unknown_command "did you mean 'sweep'?" swep)
cli_bad(no_command "no command given")
cli_bad(missing_value "--H" sweep --H)
cli_bad(repeated_option "--H" sweep --H 1 --H 2)
cli_bad(stray_argument "unexpected argument" sweep 0.5)
cli_bad(missing_config "--config: cannot read 'none.ini': No such file or directory"
        sweep --config none.ini)
cli_bad(config_is_directory "/tests/cli/data': Is a directory" sweep --config ${data})
cli_bad(malformed_config "invalid line" sweep --config ${data}/malformed.ini)
cli_bad(unknown_config_key "did you mean 'H'?" sweep --config ${data}/unknown_key.ini)
cli_bad(non_numeric_config_value "--L" sweep --config ${data}/non_numeric.ini)
cli_bad(bad_config_value "--nu" sweep --config ${data}/bad_value.ini)
cli_bad(unwritable_output "--output: cannot write 'no-such-dir/x.csv'"
        sweep -o no-such-dir/x.csv --plot out.svg)
cli_bad(unwritable_plot "--plot: cannot write 'no-such-dir/x.svg'"
        sweep -o out.csv --plot no-such-dir/x.svg)
cli_bad(output_is_directory "Is a directory" sweep -o .)
cli_bad(plot_is_output "--plot and --output name the same file" sweep -o out.csv --plot out.csv)
cli_bad(omega_range_backwards "--omega-range must be LO:HI in rad/s with 0 <= LO < HI, got '3:1'"
        sweep -o out.csv --plot p.svg --omega-range 3:1)
cli_bad(omega_range_negative "--omega-range must be LO:HI in rad/s with 0 <= LO < HI, got '-1:5'"
        sweep -o out.csv --plot p.svg --omega-range -1:5)
cli_bad(omega_range_text "--omega-range must be LO:HI" sweep -o out.csv --plot p.svg --omega-range x)
cli_bad(omega_range_without_plot "--omega-range needs --plot FILE" sweep -o out.csv --omega-range 1:2)
cli_bad(title_without_plot "--title needs --plot FILE" map --vary L --title x)
cli_bad(show_branches_zero "--show-branches must be a list of branches and ranges such as 1-3,6"
        sweep -o out.csv --plot p.svg --show-branches 0)
cli_bad(show_branches_backwards "range '3-1' runs backwards"
        sweep -o out.csv --plot p.svg --show-branches 3-1)
cli_bad(show_branches_repeat "a branch repeats" sweep -o out.csv --plot p.svg --show-branches 1-3,2)
cli_bad(show_branches_beyond "--show-branches: there is no branch 7 (the plot has branches 1-6)"
        sweep -o out.csv --plot p.svg --show-branches 7)
cli_bad(show_branches_parallel "there is no branch 6 (the plot has branches 1-5)"
        sweep --model parallel -o out.csv --plot p.svg --show-branches 6)
cli_bad(legend_count "--legend gives 2 labels, but the legend has 3 entries (one per branch drawn)"
        sweep -o out.csv --plot p.svg --show-branches 1-3 --legend a,b)
cli_bad(legend_count_compare "--legend gives 1 labels, but the legend has 2 entries (one per family)"
        compare -o out.csv --plot p.svg --legend a)
cli_bad(legend_empty_label "an empty label in 'a,,b'" sweep -o out.csv --plot p.svg --legend a,,b)
cli_bad(params_bad_value "--nu" params --nu 0.7)
cli_bad(ax_too_big_square "--ax (X-beam radius [m]) must be < half the plate's shorter side (0.5)"
        sweep --base square-plate --side 1 --ax 0.5)
cli_bad(rectangle_too_long "--side-y (square/rectangular plate: side along y [m]) must be at most 4"
        sweep --base rectangular-plate --side-y 9 --side-z 2)
cli_bad(square_unequal_sides "--side-z (rectangular plate: side along z [m]) must be equal to --side-y"
        sweep --base square-plate --side-y 2 --side-z 1)
cli_bad(side_and_side_y "--side sets both" sweep --base square-plate --side 2 --side-y 2)
cli_bad(negative_side "--side-y (square/rectangular plate: side along y [m]) must be > 0"
        sweep --base square-plate --side -2)
cli_bad(bases_unknown "--bases must be a comma-separated list" compare --bases circular,square-plate)
cli_bad(bases_and_base "--bases replaces --base" compare --base clamped --bases clamped,log-plate)
cli_bad(bases_only_one "--bases needs at least two bases" compare --bases square-plate)
cli_bad(vary_side_rectangle "--vary side is the square plate's side (--base square-plate)"
        map --base rectangular-plate --vary side --from 2 --to 3 --count 2)
cli_bad(bases_change_value "--bases: in 'square-plate:side=abc': --side (plate side [m]) must be a finite number, got 'abc'"
        compare --bases clamped,square-plate:side=abc)
cli_bad(bases_change_name "--bases: in 'clamped:lenght=1': there is no parameter 'lenght'"
        compare --bases clamped,clamped:lenght=1)
cli_bad(bases_change_form "each change must be option=value, got 'side'"
        compare --bases clamped,square-plate:side)
cli_bad(bases_change_range "--bases: on the clamped:L=-1 base: --L" compare --bases clamped,clamped:L=-1)
cli_bad(bases_twice "--bases names 'clamped:L=1' twice" compare --bases clamped:L=1,clamped:L=1)
cli_bad(inset_map "--inset is not an option of 'perpgyro map': omega is the map's colour"
        map --vary L --from 0.1 --to 0.5 --count 3 --plot m.svg --inset 0:1:0:1)
cli_bad(inset_modes "--inset is not an option of 'perpgyro modes': its panels draw mode shapes"
        modes --plot m.svg --inset 0:1:0:1)
cli_bad(legend_modes "--legend is not an option of 'perpgyro modes'" modes --plot m.svg --legend none)
cli_bad(range_plate "--omega-range is not an option of 'perpgyro plate': it draws one mode's plate field"
        plate --base circular-plate --plot p.svg --omega-range 0:1)
cli_bad(orders_range_form "--orders must be a comma-separated list of numbers > 0 (k of the lines omega = k Omega) or ranges FIRST:LAST:STEP, got '1:2'"
        critical --orders 1:2)
cli_bad(orders_range_backwards "(a range's LAST >= FIRST), got '3:1:1'" critical --orders 3:1:1)
cli_bad(orders_range_many "(at most 100000 orders)" critical --orders 1:1e6:1)
cli_bad(legend_critical "--legend is not an option of 'perpgyro critical': it draws no plot" critical --legend none)
# a base's own check names the options, not the library's members
cli_bad(bases_square_sides
        "--bases: on the square-plate base: --side-z (rectangular plate: side along z [m]) must be equal to --side-y"
        compare --bases clamped,square-plate --side-y 2 --side-z 3)
cli_bad(orders_without_plot "--orders draws on the Campbell diagram and needs --plot FILE"
        sweep --orders 1 -o out.csv)
cli_bad(asymptotes_without_plot "--asymptotes draws on the Campbell diagram and needs --plot"
        sweep --asymptotes -o out.csv)
cli_bad(bad_order "--orders must be a comma-separated list of numbers > 0"
        sweep --orders 1,-3 -o out.csv --plot out.svg)
cli_bad(empty_order "--orders must be a comma-separated list" critical --orders 1,,3)
cli_bad(critical_needs_orders "--orders is required" critical)
cli_bad(critical_bad_value "--I1 (spinner inertia about the spin axis [kg m^2]) must be > 0"
        critical --orders 1 --I1 0)
cli_bad(critical_unwritable "--output: cannot write 'no-such-dir/x.csv'"
        critical --orders 1 -o no-such-dir/x.csv)
cli_bad(bad_sensitivity "--sensitivity must be a comma-separated list of Omega|H|ax|Ex|Gx|L"
        sweep --sensitivity L,Lz)
cli_bad(asymptotes_no_plot_option "unknown option '--plot'" asymptotes --plot p.svg)
cli_bad(crossings_is_output "--crossings and --output name the same file"
        sweep --crossings out.csv -o out.csv)
cli_bad(crossings_is_plot "--crossings and --plot name the same file"
        sweep --crossings out.svg --plot out.svg)
cli_bad(crossings_unwritable "--crossings: cannot write 'no-such-dir/c.csv'"
        sweep --crossings no-such-dir/c.csv)
cli_bad(crossings_stdout "--crossings needs a file name" sweep --crossings -)
cli_bad(refine_bad_value "--L (Z-beam length [m]) must be > 0" sweep --refine --crossings c.csv --L 0)
cli_bad(refine_on_compare "unknown option '--refine'" compare --refine)
cli_bad(map_no_vary "--vary is required: one of H|ax|" map --from 1 --to 2)
cli_bad(map_unknown_vary "did you mean 'thickness'?" map --vary thicknes --from 1 --to 2)
cli_bad(map_no_from "--from is required" map --vary L --to 2)
cli_bad(map_bad_to "--to must be a finite number, got 'x'" map --vary L --from 1 --to x)
cli_bad(map_zero_count "--count must be an integer in [1, 100000], got '0'"
        map --vary L --from 0.1 --to 1 --count 0)
cli_bad(map_count_one "--count 1 needs --from = --to" map --vary L --from 0.1 --to 1 --count 1)
cli_bad(map_log_zero "--log needs --from and --to > 0" map --vary L --from 0 --to 1 --log)
cli_bad(map_bad_value "--vary ax = 1 (value 4 of 5): --ax (X-beam radius [m]) must be < --R (1)"
        map --vary ax --from 0.25 --to 1.25 --count 5 --base log-plate)
cli_bad(map_first_bad_value "--vary nu = 0.5 (value 2 of 3): --nu"
        map --vary nu --from 0.3 --to 0.7 --count 3)
cli_bad(map_too_many "is more than 1e8 points" map --vary L --from 0.1 --to 1 --count 100000 --omax 2000)
cli_bad(map_bad_branch "--branch must be an integer in [1, 6], got '7'"
        map --vary L --from 0.1 --to 1 --branch 7 --plot out.svg)
cli_bad(map_branch_no_plot "--branch needs --plot FILE" map --vary L --from 0.1 --to 1 --branch 2)
cli_bad(map_branch_contours "--branch and --contours exclude each other"
        map --vary L --from 0.1 --to 1 --branch 2 --contours --plot out.svg)
cli_bad(map_no_format "unknown option '--format'" map --vary L --from 0.1 --to 1 --format long)
cli_bad(map_bad_param "--H (X-beam length [m]) must be > 0" map --vary L --from 0.1 --to 1 --H 0)
cli_bad(map_plot_is_output "--plot and --output name the same file"
        map --vary L --from 0.1 --to 1 -o out.csv --plot out.csv)

# The same-file check compares files, not names: ./out.csv is out.csv (a symbolic link too,
# in cases.sh same_file).
cli_bad(plot_is_output_dot "--plot and --output name the same file" sweep -o out.csv --plot ./out.csv)
cli_bad(map_plot_is_output_dot "--plot and --output name the same file"
        map --vary L --from 0.1 --to 1 -o ./out.csv --plot out.csv)
cli_bad(modes_plot_is_output_dot "--plot and --output name the same file"
        modes --Omega 1 -o out.csv --plot ./out.csv)
cli_bad(plate_plot_is_output_path "--plot and --output name the same file"
        plate --base circular-plate --Omega 1 --branch 1 -o out.csv --plot ../work/out.csv)
cli_bad(crossings_is_output_dot "--crossings and --output name the same file"
        sweep --crossings ./out.csv -o out.csv)

# The command table: every command named by the unknown-command errors; help CMD.
cli_bad(unknown_command_lists_all
        "(commands: sweep, compare, map, params, critical, asymptotes, modes, plate, plot)" frobnicate)
cli_bad(option_before_command
        "expected a command (sweep, compare, map, params, critical, asymptotes, modes, plate or plot)"
        --frobnicate)
cli_bad(help_unknown_command "unknown command 'swep'" help swep)
cli_bad(help_extra_argument "unexpected argument 'extra' after 'perpgyro help sweep'"
        help sweep extra)

# Beams with mass (--rho-x, --rho-z, --n-branches): bad input; good input is cases.sh beam_mass.
cli_bad(rho_negative "--rho-x (X-beam density [kg/m^3]) must be >= 0, got -1" sweep --rho-x -1)
cli_bad(rho_nan "--rho-z (Z-beam density [kg/m^3]) must be a finite number, got 'nan'"
        sweep --rho-z nan)
cli_bad(n_branches_massless
        "--n-branches 7: massless beams have 6 branches (--model perpendicular), so it must be in [1, 6]"
        sweep --n-branches 7)
cli_bad(n_branches_parallel "massless beams have 5 branches (--model parallel)"
        sweep --model parallel --n-branches 6)
cli_bad(n_branches_zero
        "--n-branches (branches computed and written) must be an integer in [1, 200], got '0'"
        sweep --n-branches 0 --rho-x 1)
cli_bad(n_branches_201 "must be an integer in [1, 200], got '201'" sweep --n-branches 201)
cli_bad(n_branches_text "must be an integer in [1, 200], got 'six'" sweep --n-branches six)
cli_bad(rho_map_model "solved for --model perpendicular and parallel, got 'ex-ctbc'"
        map --vary rho-x --from 0 --to 10 --count 2 --model ex-ctbc)
cli_bad(rho_map_parallel_z "--vary rho-z: the parallel gyroscope has no Z-beam"
        map --vary rho-z --from 0 --to 10 --count 2 --model parallel)
cli_bad(rho_map_massless_value "--vary rho-x = 0 (value 1 of 2): massless beams have 6 branches, --n-branches 8 needs a density > 0"
        map --vary rho-x --from 0 --to 2700 --count 2 --n-branches 8 --omax 0)
cli_bad(n_branches_map_massless "--n-branches 7: massless beams have 6 branches"
        map --vary L --from 0.1 --to 0.5 --n-branches 7)
cli_bad(rho_compare_negative "--rho-z (Z-beam density [kg/m^3]) must be >= 0" compare --rho-z -1)
cli_bad(rho_modes_shown "--show-branches: there is no branch 7 (the modes are 1-6)"
        modes --Omega 1 --rho-z 1 --show-branches 7 --plot m.svg)
cli_bad(rho_modes_shown_branch "--show-branches and --branch exclude each other"
        modes --Omega 1 --rho-z 1 --n-branches 8 --show-branches 7 --branch 2 --plot m.svg)
cli_bad(n_branches_modes_massless "--n-branches is for beams with mass" modes --Omega 1 --n-branches 3)
cli_bad(modes_parallel_mass_plot "--plot draws the perpendicular model's frame"
        modes --model parallel --rho-x 1 --Omega 1 --plot x.svg)
cli_bad(rho_critical_model "solved for --model perpendicular and parallel, got 'ex-ctbc'"
        critical --orders 1 --rho-x 1 --model ex-ctbc)
cli_bad(n_branches_critical_massless "--n-branches is for beams with mass (--rho-x, --rho-z)"
        critical --orders 1 --n-branches 3)
cli_bad(n_branches_critical_range "--n-branches (branches computed and written) must be an integer in [1, 200]"
        critical --orders 1 --rho-x 1 --n-branches 201)
cli_bad(n_branches_asymptotes_massless "--n-branches is for beams with mass (--rho-x, --rho-z)"
        asymptotes --n-branches 3)
cli_bad(n_branches_asymptotes_range "--n-branches (branches computed and written) must be an integer in [1, 200], got '201'"
        asymptotes --rho-x 1 --n-branches 201)
cli_bad(rho_asymptotes_model "solved for --model perpendicular and parallel, got 'ex-ctbc'"
        asymptotes --rho-x 1 --model ex-ctbc)
cli_bad(rho_plate_branch "--branch (branch) must be an integer in [1, 200], got '201'"
        plate --branch 201 --rho-x 1 --base circular-plate --Omega 1 -o p.csv)
cli_bad(rho_plate_model "--model"
        plate --branch 1 --rho-x 1 --base circular-plate --Omega 1 --model parallel -o p.csv)
cli_bad(vary_rho_negative "--vary rho-x = -1 (value 1 of 2): --rho-x (X-beam density [kg/m^3]) must be >= 0"
        map --vary rho-x --from -1 --to 1 --count 2)
cli_bad(sensitivity_rho "--sensitivity" sweep --sensitivity rho-x)
cli_bad(rho_model "solved for --model perpendicular and parallel, got 'ex-ctbc' (its tip conditions carry the spinner along a massless Z-beam)"
        sweep --rho-x 1 --model ex-ctbc)
cli_bad(rho_parallel_z "--rho-z 1: the parallel gyroscope has no Z-beam, so --rho-z must be 0"
        sweep --rho-z 1 --model parallel)
cli_bad(rho_modes_ex_ctbc "solved for --model perpendicular and parallel, got 'ex-ctbc'"
        modes --Omega 1 --rho-x 1 --model ex-ctbc)
cli_bad(rho_asymptotes_parallel_z "--rho-z 1: the parallel gyroscope has no Z-beam"
        asymptotes --rho-x 1 --rho-z 1 --model parallel)
cli_bad(rho_asymptotes_without_plot "--asymptotes draws on the Campbell diagram and needs --plot"
        sweep --rho-x 1 --asymptotes -o out.csv)
cli_bad(rho_bad_order "--orders must be a comma-separated list of numbers > 0"
        sweep --rho-x 1 --orders 0 --plot x.svg)
# the parallel gyroscope has no Z-beam and no junction: their constants are refused by name
set(parallel_names "Omega|H|ax|Ex|Gx|m|I0|I1|R|thickness|Ep|nu")
foreach(p L junction-angle az Ez Gz rho-z)
  cli_bad(rho_sensitivity_parallel_${p}
          "--sensitivity must be a comma-separated list of ${parallel_names}|rho-x with beams with mass for --model parallel, got '${p}' (the parallel gyroscope has no Z-beam and no junction)"
          sweep --rho-x 1 --model parallel --sensitivity Omega,${p})
endforeach()
cli_bad(sensitivity_parallel_L
        "--sensitivity must be a comma-separated list of ${parallel_names} for --model parallel, got 'L' (the parallel gyroscope has no Z-beam and no junction)"
        sweep --model parallel --sensitivity L)
cli_bad(sensitivity_parallel_rho "--sensitivity must be a comma-separated list of ${parallel_names} for --model parallel, got 'rho-x'"
        sweep --model parallel --sensitivity rho-x)
cli_bad(rho_sensitivity_iz "--sensitivity must be a comma-separated list of Omega|H|ax|Ex|Gx|L|junction-angle|az|Ez|Gz|m|I0|I1|R|thickness|Ep|nu|rho-x|rho-z with beams with mass, got 'Iz'"
        sweep --rho-x 1 --sensitivity Iz)
cli_bad(n_branches_orders "--orders needs every branch" sweep --n-branches 3 --orders 1 --plot x.svg)
cli_bad(n_branches_refine "--refine needs every branch" sweep --n-branches 3 --refine)

# --units: bad input (good input: cases.sh units).
cli_bad(units_unknown "--units must be rad/s|hz|rpm, got 'khz'" sweep --units khz)
cli_bad(units_misspelt "did you mean 'rpm'?" critical --orders 1 --units rmp)
cli_bad(units_params "unknown option '--units'" params --units hz)
cli_bad(units_plate "unknown option '--units'" plate --branch 1 --units hz)
cli_bad(units_omega_range "--omega-range must be LO:HI in Hz with 0 <= LO < HI"
        sweep --units hz --omega-range 5:1 --plot x.svg)
cli_bad(units_inset "the window's Omega within the sweep's (0 to 254.64790894703253)"
        sweep --units hz --inset 300:400:1:2 --plot x.svg)

# --meta: bad input (good input: cases.sh meta).
cli_bad(meta_dash "--meta needs a file name" sweep --meta -)
cli_bad(meta_is_output "--meta and --output name the same file 'x.csv'" sweep -o x.csv --meta x.csv)
cli_bad(meta_is_plot "--meta and --plot name the same file './x.svg'" sweep --plot x.svg --meta ./x.svg)
cli_bad(meta_unwritable "--meta: cannot write 'no-such-dir/m.json'" critical --orders 1 --meta no-such-dir/m.json)

# plot: bad input (good input: cases.sh plot_overlay).
cli_bad(plot_no_files "plot needs one or more CSV files" plot --plot x.svg)
cli_bad(plot_no_plot "plot needs --plot FILE" plot ${data}/sweep_short.csv)
cli_bad(plot_missing "plot: cannot read 'missing.csv': No such file or directory"
        plot missing.csv --plot x.svg)
cli_bad(plot_directory "plot: cannot read" plot @SRC@/tests --plot x.svg)
cli_bad(plot_not_a_sweep "its first column is 'L', not Omega" plot ${data}/map_short.csv --plot x.svg)
cli_bad(plot_garbage "line 3: 'abc' is not a number" plot ${data}/garbage.csv --plot x.svg)
cli_bad(plot_ragged "line 2: 3 fields, the header has 8" plot ${data}/ragged.csv --plot x.svg)
cli_bad(plot_labels "--labels gives 1 labels for 2 files"
        plot ${data}/sweep_short.csv ${data}/sweep_short.csv --labels a --plot x.svg)
cli_bad(plot_inset "--inset: the window's Omega must lie within the files' (0 to 2)"
        plot ${data}/sweep_short.csv --inset 5:6:1:2 --plot x.svg)
cli_bad(plot_same_file "name the same file" plot ${data}/sweep_short.csv --plot ${data}/sweep_short.csv)
cli_bad(plot_option "unknown option '--L'" plot ${data}/sweep_short.csv --L 1 --plot x.svg)

cli_bad(modes_show_branches_none "--show-branches: there is no branch 7 (the modes are 1-6)"
        modes --Omega 10 --show-branches 7 --plot x.svg)
cli_bad(modes_show_branches_and_branch "--show-branches and --branch exclude each other"
        modes --Omega 10 --branch 2 --show-branches 2 --plot x.svg)

# map's plot options: bad input (good input: cases.sh map_svg).
cli_bad(map_show_branches_colour_map "--show-branches picks the branches --contours draws"
        map --vary L --from 0.1 --to 1 --count 2 --omax 10 --show-branches 2 --plot x.svg)
cli_bad(map_show_branches_none "--show-branches: there is no branch 9 (the map has branches 1-6)"
        map --vary L --from 0.1 --to 1 --count 2 --omax 10 --contours --show-branches 9 --plot x.svg)
cli_bad(map_legend_colour_map "--legend is for --contours"
        map --vary L --from 0.1 --to 1 --count 2 --omax 10 --legend none --plot x.svg)
cli_bad(map_legend_count "--legend gives 2 labels, but the map contours 6 branches"
        map --vary L --from 0.1 --to 1 --count 2 --omax 10 --contours --legend a,b --plot x.svg)
cli_bad(map_omega_range_no_plot "--omega-range needs --plot FILE"
        map --vary L --from 0.1 --to 1 --count 2 --omax 10 --omega-range 1:2)

# The junction angle: good input (cases.sh junction_angle) and bad.
add_test(NAME cli.junction_angle
         COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cases.sh ${cli} ${PROJECT_SOURCE_DIR}
                 junction_angle)
set(angle_what "--junction-angle (angle between the X-beam (to the base) and the Z-beam (to the tip) [deg])")
cli_bad(junction_angle_zero "${angle_what} must be in (0, 180], got 0" sweep --junction-angle 0)
cli_bad(junction_angle_200 "${angle_what} must be in (0, 180], got 200" sweep --junction-angle 200)
cli_bad(junction_angle_nan "${angle_what} must be a finite number, got 'nan'"
        sweep --junction-angle nan)
cli_bad(junction_angle_tip_below_base
        "must be > acos(--H/--L) = 60, so that the tip stays above the base (--H - --L cos(angle) > 0), got 45"
        sweep --L 2 --junction-angle 45)
cli_bad(junction_angle_map "--vary junction-angle = 30 (value 1 of 3): ${angle_what} must be > acos(--H/--L)"
        map --vary junction-angle --from 30 --to 90 --count 3 --L 1.5)

# Output integrity: SIGINT, SIGTERM, SIGKILL and a full disk (/dev/full) mid-sweep, a full
# disk and a closed pipe for every command (interrupted.sh).
foreach(case sigint sigterm sigkill dev_full dev_full_stdout dev_full_all closed_pipe)
  add_test(NAME cli.interrupted.${case}
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/interrupted.sh ${cli} ${case})
endforeach()

# modes and plate; the command table; the same-file check
foreach(case modes_csv modes_mass plate_outputs sweep_whirl modes_models plate_animate help_command
             unknown_command same_file config_errors decimal_grid failed_roots_nan
             modes_match_sweep plot_formats inset)
  add_test(NAME cli.${case}
           COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/cases.sh ${cli} ${PROJECT_SOURCE_DIR}
                   ${case})
endforeach()
cli_bad(plot_extension "--plot writes .svg, .png or .pdf, chosen by the extension" sweep --plot out.jpg)
cli_bad(plot_extension_map "--plot writes .svg, .png or .pdf, chosen by the extension"
        map --vary L --from 0.1 --to 0.2 --count 2 --plot out.eps)
cli_bad(inset_three "--inset must be OMIN:OMAX:WMIN:WMAX in rad/s with OMIN < OMAX"
        sweep --plot x.svg --inset 1:2:3)
cli_bad(inset_five "--inset must be OMIN:OMAX:WMIN:WMAX" sweep --plot x.svg --inset 1:2:3:4:5)
cli_bad(inset_order "--inset must be OMIN:OMAX:WMIN:WMAX" sweep --plot x.svg --inset 5:1:0:1)
cli_bad(inset_negative "0 <= WMIN < WMAX, got '0:1:-1:2'" sweep --plot x.svg --inset 0:1:-1:2)
cli_bad(inset_text "--inset must be OMIN:OMAX:WMIN:WMAX" compare --plot x.svg --inset a:1:0:1)
cli_bad(inset_outside "the window's Omega within the sweep's (0 to 1600)"
        sweep --plot x.svg --inset 2000:3000:0:1)
cli_bad(inset_no_plot "--inset needs --plot FILE" sweep -o out.csv --inset 1:2:3:4)
cli_bad(plate_animate_png "--animate draws an SVG animation: give --plot FILE.svg"
        plate --base circular-plate --Omega 1 --branch 1 --animate --plot out.png)
cli_bad(modes_no_omega "--Omega (gyricity [rad/s]) is required" modes)
cli_bad(modes_bad_omega "--Omega (gyricity [rad/s]) must be a finite number" modes --Omega x)
cli_bad(modes_bad_branch "--branch (branch) must be an integer in [1, 6]" modes --Omega 1 --branch 7)
cli_bad(modes_parallel_plot "--plot draws the perpendicular model's frame"
        modes --Omega 1 --model parallel --plot m.svg)
cli_bad(modes_parallel_branch "--branch (branch) must be an integer in [1, 5], got '6'"
        modes --Omega 1 --model parallel --branch 6)
cli_bad(plate_parallel "--model must be perpendicular for the plate field"
        plate --Omega 1 --branch 1 --model parallel --plot p.svg)
cli_bad(plate_animate_no_plot "--animate draws an SVG and needs --plot FILE"
        plate --base circular-plate --Omega 1 --branch 1 --animate -o f.csv)
cli_bad(whirl_on_compare "unknown option '--whirl'" compare --whirl)
cli_bad(plate_clamped "--base clamped has no circular plate to draw" plate --Omega 1 --branch 1 --plot p.svg)
cli_bad(plate_bad_frames "--frames (phases drawn) must be an integer in [1, 48]"
        plate --base circular-plate --Omega 1 --branch 1 --frames 0 --plot p.svg)

# map --vary P computes what sweep --P computes, for every parameter of the table.
add_test(NAME cli.vary_matches_sweep
         COMMAND ${BASH} ${CMAKE_CURRENT_SOURCE_DIR}/vary_matches_sweep.sh ${cli})

# The CSV's numbers: the exact shortest-form route against std::to_chars (docs/output.md §1).
add_executable(cli_shortest shortest.cpp)
target_link_libraries(cli_shortest PRIVATE perpgyro_test_main perpgyro_cli_core)
perpgyro_warnings(cli_shortest)
catch_discover_tests(cli_shortest TEST_PREFIX "cli_shortest: ")
