# Command-line tests of the apps.
add_test(NAME "cli: bad input gives one-line errors and writes nothing"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_input.sh $<TARGET_FILE:sph_run> ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
add_test(NAME "cli: sph_run writes a complete run folder"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_run_folder.sh $<TARGET_FILE:sph_run> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run_folder)
set_tests_properties("cli: bad input gives one-line errors and writes nothing"
  "cli: sph_run writes a complete run folder" PROPERTIES LABELS cli
  ENVIRONMENT OMP_NUM_THREADS=1)

# validate: errors, and a short run of each case (each a few seconds on one thread).
foreach(mode errors granular_collapse zech_dambreak flume_case2 pipeline_scour rough_channel)
  set(name "cli: validate ${mode}")
  if(mode STREQUAL errors)
    set(name "cli: validate: unknown case, bad --set, usage and folder errors")
  endif()
  add_test(NAME "${name}"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate.sh $<TARGET_FILE:validate>
      ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/validate_${mode} ${mode})
  set_tests_properties("${name}" PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
endforeach()

add_test(NAME "cli: bridge_scour writes every output, exact mass, no particle lost"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bridge_scour.sh $<TARGET_FILE:bridge_scour> ${CMAKE_CURRENT_BINARY_DIR}/bridge_scour)
set_tests_properties("cli: bridge_scour writes every output, exact mass, no particle lost"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1)
add_test(NAME "cli: scour_sweep local mode: sweep.csv, plots, reruns skip finished cases, failures reported, a signal interrupts and the rerun resumes exactly"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scour_sweep.sh $<TARGET_FILE:scour_sweep> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scour_sweep)
set_tests_properties("cli: scour_sweep local mode: sweep.csv, plots, reruns skip finished cases, failures reported, a signal interrupts and the rerun resumes exactly"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 300)
add_test(NAME "cli: scour_sweep --ensemble 2: members by seed, ensemble.csv mean and standard deviation"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scour_sweep_ensemble.sh $<TARGET_FILE:scour_sweep> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scour_sweep_ensemble)
set_tests_properties("cli: scour_sweep --ensemble 2: members by seed, ensemble.csv mean and standard deviation"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 300)
add_test(NAME "cli: scour_sweep over the near field: an inflow section per opening height feeds its cases; mismatched, missing or overridden inflows refused"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scour_sweep_inflows.sh $<TARGET_FILE:scour_sweep> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scour_sweep_inflows)
set_tests_properties("cli: scour_sweep over the near field: an inflow section per opening height feeds its cases; mismatched, missing or overridden inflows refused"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 180)
# Needs root and slurm-wlm + munge (scripts/install_deps.sh): it starts a private one-node cluster.
add_test(NAME "cli: scour_sweep under Slurm: job array, dependent merge; a time limit resumes, merged sweep.csv equals the uninterrupted"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scour_sweep_slurm.sh $<TARGET_FILE:scour_sweep> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scour_sweep_slurm)
set_tests_properties("cli: scour_sweep under Slurm: job array, dependent merge; a time limit resumes, merged sweep.csv equals the uninterrupted"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 600)
# convergence: a 3-level dam-break ladder with the knobs (about 5 s on one thread) and bad input.
add_test(NAME "cli: convergence: 3-level ladder, observed order, knobs, plot; bad --dp"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_convergence.sh $<TARGET_FILE:convergence> ${CMAKE_CURRENT_BINARY_DIR}/convergence)
set_tests_properties("cli: convergence: 3-level ladder, observed order, knobs, plot; bad --dp"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 180)

# Robustness: restart bit for bit, kill safety, numerical failures, removal with exact mass.
function(sph_run_test script name)
  add_test(NAME "${name}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh
    $<TARGET_FILE:sph_run> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${script})
  set_tests_properties("${name}" PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
endfunction()
sph_run_test(test_restart "cli: restart: N steps + resume to M steps = M steps, byte for byte (water, sediment, gate + evolving h, leapfrog, Verlet list)")
sph_run_test(test_kill "cli: kill: SIGKILL mid-checkpoint keeps the previous one, resume is byte-identical; SIGTERM checkpoints, exit 5")
sph_run_test(test_failures "cli: numerical failures (NaN, dt collapse, wall moved, density, outside) exit 6 naming particle and step; jet removal keeps exact mass")
sph_run_test(test_extend "cli: extend: a run to 0.05 s resumed with --end-time 0.1 = the straight 0.1 s run, byte for byte")
set(full_disk "cli: full disk (2 MB tmpfs) and too-large scene: one-line error, exit code, no *.tmp, run.json completed = false")
sph_run_test(test_full_disk "${full_disk}")
# It mounts a tmpfs (root): without one it skips (77) after the too-large scene's checks.
set_tests_properties("${full_disk}" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "cli: bridge_scour --resume continues every output byte for byte"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bridge_resume.sh $<TARGET_FILE:bridge_scour> ${CMAKE_CURRENT_BINARY_DIR}/bridge_resume)
set_tests_properties("cli: bridge_scour --resume continues every output byte for byte"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 180)
add_test(NAME "cli: scour_ladder.py: order and Richardson value of a known ladder, oscillation banded, a running level counted"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_scour_ladder.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scour_ladder)
set_tests_properties("cli: scour_ladder.py: order and Richardson value of a known ladder, oscillation banded, a running level counted"
  PROPERTIES LABELS cli TIMEOUT 60)
add_test(NAME "cli: bridge_sensitivity.py and plot_sensitivity.py: rows plotted in cm, an ensemble's mean +- sd as the table's, a running row left out, bad input refused"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sensitivity_plot.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sensitivity_plot)
set_tests_properties("cli: bridge_sensitivity.py and plot_sensitivity.py: rows plotted in cm, an ensemble's mean +- sd as the table's, a running row left out, bad input refused"
  PROPERTIES LABELS cli TIMEOUT 120)

# The one command-line dialect on every app (issue 17, item 4): --version, --help with the common
# flags and the exit codes, a bad flag; run.log and run.json's provenance (a few seconds).
add_test(NAME "cli: every app: --version, --help (common flags, exit codes), bad flag; run.log, run.json provenance"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_common_flags.sh $<TARGET_FILE_DIR:sph_run>
    ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/common_flags ${PROJECT_VERSION})
set_tests_properties("cli: every app: --version, --help (common flags, exit codes), bad flag; run.log, run.json provenance"
  PROPERTIES LABELS cli ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 120)
sph_run_test(test_probes "cli: [[probes]] read the hydrostatic tank's pressure within 1% (the linear floor probe too; the mean floor within h / H), probes.csv with units, resumed byte for byte")
