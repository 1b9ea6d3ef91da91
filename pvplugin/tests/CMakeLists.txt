# pvbatch tests of the SplatSPH plugin and the render scripts (label pvbatch; docs/paraview.md).
# They need pvpython/pvbatch (python3-paraview) and xvfb-run (xvfb, xauth); without them they are
# not registered. Each xvfb-run starts its display search at its own number (-n) so parallel
# tests do not race for one display.
find_program(SPLAT_PVPYTHON pvpython)
find_program(SPLAT_PVBATCH pvbatch)
find_program(SPLAT_PARAVIEW paraview)
find_program(SPLAT_XVFB_RUN xvfb-run)
if(NOT SPLAT_PVPYTHON OR NOT SPLAT_PVBATCH OR NOT SPLAT_XVFB_RUN)
  message(WARNING "pvplugin tests skipped: need pvpython, pvbatch (python3-paraview) and xvfb-run (xvfb, xauth)")
  return()
endif()

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(data ${CMAKE_CURRENT_BINARY_DIR}/data)
set(plugin $<TARGET_FILE:SplatSPH>)
set(launcher ${CMAKE_BINARY_DIR}/share/splatsph/scripts/splat-render)
set(synthetic ${data}/synthetic/synthetic.pvd)
set(smoke ${data}/smoke-2d/smoke-2d.pvd)
set(xvfb_display 310)
# splat_xvfb(<var>): a command prefix running under its own Xvfb (display search from a fresh -n).
# -noreset: by default Xvfb resets when its last client disconnects, and a test that starts a second
# pvbatch on the same display then sometimes loses the connection during the reset (abort, 134).
macro(splat_xvfb var)
  math(EXPR xvfb_display "${xvfb_display} + 11")
  set(${var} ${SPLAT_XVFB_RUN} -a -n ${xvfb_display} -s "-screen 0 1920x1080x24 -noreset")
endmacro()
function(splat_pvbatch_test name)
  cmake_parse_arguments(T "" "" "COMMAND;FIXTURES;ENV;TIMEOUT" ${ARGN})
  add_test(NAME pvbatch.${name} COMMAND ${T_COMMAND})
  set_tests_properties(pvbatch.${name} PROPERTIES LABELS pvbatch TIMEOUT 300
    FAIL_REGULAR_EXPRESSION "FAIL |Traceback")
  if(T_FIXTURES)
    set_tests_properties(pvbatch.${name} PROPERTIES FIXTURES_REQUIRED "${T_FIXTURES}")
  endif()
  if(T_ENV)
    set_tests_properties(pvbatch.${name} PROPERTIES ENVIRONMENT "${T_ENV}")
  endif()
endfunction()

# Fixtures: a synthetic 3D run with all three phases in every frame (no solver needed) and a
# short real run of the smoke case.
add_test(NAME pvbatch.fixture_synthetic_run
  COMMAND ${SPLAT_PVPYTHON} --dr ${here}/fixtures/make_synthetic_run.py ${data}/synthetic --frames 6)
set_tests_properties(pvbatch.fixture_synthetic_run PROPERTIES LABELS pvbatch FIXTURES_SETUP splat_synthetic)
add_test(NAME pvbatch.fixture_smoke_run
  COMMAND $<TARGET_FILE:splatsph> run ${SPLAT_SOURCE_DIR}/cases/smoke-2d.toml -o ${data}/smoke-2d --force -q)
set_tests_properties(pvbatch.fixture_smoke_run PROPERTIES LABELS pvbatch FIXTURES_SETUP splat_smoke TIMEOUT 600)

# The plugin loads in pvpython, pvbatch (LoadPlugin), through PV_PLUGIN_PATH, and in the GUI.
splat_pvbatch_test(plugin_loads_pvpython COMMAND ${SPLAT_PVPYTHON} --dr ${here}/check_plugin_loads.py ${plugin})
splat_xvfb(x)
splat_pvbatch_test(plugin_loads_pvbatch COMMAND ${x} ${SPLAT_PVBATCH} --dr ${here}/check_plugin_loads.py ${plugin})
splat_xvfb(x)
splat_pvbatch_test(plugin_loads_pv_plugin_path
  COMMAND ${x} ${SPLAT_PVBATCH} --dr ${here}/check_plugin_loads.py --preloaded
  ENV "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:SplatSPH>")
if(SPLAT_PARAVIEW)
  splat_xvfb(x)
  splat_pvbatch_test(plugin_loads_gui
    COMMAND ${x} ${SPLAT_PARAVIEW} --dr --script=${here}/gui_check_plugin.py --exit
    ENV "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:SplatSPH>;SPLAT_TESTS_DIR=${here}")
  set_tests_properties(pvbatch.plugin_loads_gui PROPERTIES PASS_REGULAR_EXPRESSION "\n0 failure\\(s\\)")
endif()

# Each proxy runs and gives non-empty, consistent output (pvbatch, LoadPlugin).
splat_xvfb(x)
splat_pvbatch_test(proxies_synthetic COMMAND ${x} ${SPLAT_PVBATCH} --dr ${here}/check_proxies.py ${plugin} ${synthetic}
  FIXTURES splat_synthetic)
splat_xvfb(x)
splat_pvbatch_test(proxies_smoke_run COMMAND ${x} ${SPLAT_PVBATCH} --dr ${here}/check_proxies.py ${plugin} ${smoke}
  FIXTURES splat_smoke)

# Rendered PNGs: size, phase colours, scale bar, montage; the launcher's error messages.
splat_xvfb(x)
splat_pvbatch_test(render_synthetic
  COMMAND ${x} ${SPLAT_PVPYTHON} --dr ${here}/check_render.py ${launcher} ${synthetic} ${CMAKE_CURRENT_BINARY_DIR}/render_synthetic
  FIXTURES splat_synthetic)
splat_xvfb(x)
splat_pvbatch_test(render_smoke_run
  COMMAND ${x} ${SPLAT_PVPYTHON} --dr ${here}/check_render.py ${launcher} ${smoke} ${CMAKE_CURRENT_BINARY_DIR}/render_smoke
    --expect-phases any --views side,section
  FIXTURES splat_smoke)
splat_pvbatch_test(render_errors COMMAND ${SPLAT_PVPYTHON} --dr ${here}/check_render_errors.py ${launcher} ${synthetic}
  FIXTURES splat_synthetic)

# The example extraction script's CSV matches `splatsph metrics`.
splat_pvbatch_test(example_csv_matches_metrics
  COMMAND ${SPLAT_PVPYTHON} --dr ${here}/check_example_csv.py $<TARGET_FILE:splatsph>
    ${CMAKE_BINARY_DIR}/share/splatsph/examples/extract_metrics.py ${plugin} ${smoke} ${CMAKE_CURRENT_BINARY_DIR}/example_csv
  FIXTURES splat_smoke)

# `splatsph render` hands its arguments to the launcher and returns its exit code.
splat_xvfb(x)
splat_pvbatch_test(cli_render
  COMMAND ${x} sh ${here}/check_cli_render.sh $<TARGET_FILE:splatsph> ${synthetic} ${CMAKE_CURRENT_BINARY_DIR}/cli_render
  FIXTURES splat_synthetic)
