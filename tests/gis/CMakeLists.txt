# GIS input (src/gis): rasters, shorelines and CRS checks on files the tests make with GDAL.
seiche_add_test(test_gis
  SOURCES raster_test.cpp shoreline_test.cpp gis_files.cpp
  LIBS seiche_gis GDAL::GDAL
  LABELS gis)

# The same through the real binary (runs `seiche`: build it first).
seiche_add_test(test_gis_cli
  SOURCES gis_cli_test.cpp gis_files.cpp ${PROJECT_SOURCE_DIR}/tests/errors/seiche_process.cpp
  LIBS GDAL::GDAL
  LABELS gis errors)
add_dependencies(test_gis_cli seiche)
