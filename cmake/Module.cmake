# md3r_add_module(<name> SOURCES ... [DEPS ...]): one static library per module.
# Include paths are rooted at the repository top, so code includes "loaders/md3/md3_reader.h".
function(md3r_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${M_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY MD3R_MODULES ${name})
endfunction()
