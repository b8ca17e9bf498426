# md3r_add_module(<name> SOURCES ... [DEPS ...]): one static library per module.
# Include paths are rooted at the repository top, so code includes "loaders/md3/md3_reader.h".
# A module folder with no .cpp yet becomes an INTERFACE library (header-only for now).
function(md3r_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  if(M_SOURCES)
    add_library(${name} STATIC ${M_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${M_DEPS})
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${M_DEPS})
  endif()
  set_property(GLOBAL APPEND PROPERTY MD3R_MODULES ${name})
endfunction()
