# pvplugin: the SplatSPH ParaView plugin (server-manager XML over the SplatFilters module), the
# offscreen render scripts and the colour-map presets (docs/paraview.md).
#
# Build-tree layout (the same relative layout is installed under CMAKE_INSTALL_PREFIX):
#   lib/paraview-5.11/plugins/SplatSPH/SplatSPH.so   the plugin (LoadPlugin / PV_PLUGIN_PATH)
#   lib/paraview-5.11/plugins/splatsph.plugins.xml   plugin config file (PV_PLUGIN_CONFIG_FILE)
#   share/splatsph/scripts/splat-render              launcher: finds pvbatch, starts Xvfb if needed
#   share/splatsph/scripts/splat_render.py           the pvbatch script (+ splat_*.py helpers)
#   share/splatsph/presets/SplatSPH_*.json           colour maps (ParaView JSON presets)
#   share/splatsph/examples/*.py                     pvpython examples
set(SPLAT_PV_SUBDIR "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")

paraview_plugin_scan(
  PLUGIN_FILES      ${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin
  PROVIDES_PLUGINS  splat_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)
paraview_plugin_build(
  PLUGINS              ${splat_plugins}
  LIBRARY_SUBDIRECTORY ${SPLAT_PV_SUBDIR}
  PLUGINS_FILE_NAME    "splatsph.plugins.xml"
  TARGET               splatsph_paraview_plugins
  INSTALL_HEADERS      OFF)

# Scripts, presets and examples are copied into the build tree so the CLI finds them at
# <bin>/../share/splatsph/... in the build tree as after `make install`.
set(splat_share_files
  scripts/splat-render
  scripts/splat_render.py
  scripts/splat_scene.py
  scripts/splat_camera.py
  scripts/splat_montage.py
  scripts/splat_errors.py
  scripts/splat_zoom.py
  scripts/splat_plots.py
  presets/SplatSPH_Phase.json
  presets/SplatSPH_Temperature.json
  examples/extract_metrics.py
)
set(splat_share_outputs)
foreach(f IN LISTS splat_share_files)
  set(out ${CMAKE_BINARY_DIR}/share/splatsph/${f})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f}
    COMMENT "Copying ${f} to share/splatsph")
  list(APPEND splat_share_outputs ${out})
  get_filename_component(dir ${f} DIRECTORY)
  if(f STREQUAL "scripts/splat-render")
    install(PROGRAMS ${f} DESTINATION ${CMAKE_INSTALL_DATADIR}/splatsph/${dir})
  else()
    install(FILES ${f} DESTINATION ${CMAKE_INSTALL_DATADIR}/splatsph/${dir})
  endif()
endforeach()
add_custom_target(splatsph_share ALL DEPENDS ${splat_share_outputs})

if(SPLAT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
