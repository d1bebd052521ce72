# lemmm_formats: file formats (OpenSim Storage files, CSV, ScaleSet and ExternalLoads files, the bodies' mass
# properties of a model file, the thesis' input and output files). Pure parsing and formatting: no HTTP, no
# JSON; it needs the core only for the coordinate names and Trial.
add_library(lemmm_formats
  src/text.cpp
  src/storage_reader.cpp
  src/storage_writer.cpp
  src/trial_assembly.cpp
  src/thesis_input.cpp
  src/thesis_output.cpp
  src/scale_set.cpp
  src/xml.cpp
  src/external_loads.cpp
  src/osim_bodies.cpp
  src/c3d.cpp)
target_include_directories(lemmm_formats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(lemmm_formats PUBLIC lemmm_core PRIVATE lemmm_warnings PkgConfig::TINYXML2)
