paraview_add_plugin(SplatSPH
  VERSION            ${PROJECT_VERSION}
  MODULES            SplatSPH::SplatFilters
  SERVER_MANAGER_XML SplatSPH.xml
  XML_DOCUMENTATION  ON)
