# Configures the project once per layer with WHEELTWIN_LAYERS set to that layer alone (run by
# CTest with -DSOURCE_DIR=<repository> -DWORK=<scratch folder> -DLAYERS=<all layers>
# -DGENERATOR=<generator>): each subset must configure with its tests and benchmarks, pulling in
# the layers it links and nothing else failing.
cmake_minimum_required(VERSION 3.25)
set(failed "")
foreach(layer IN LISTS LAYERS)
  set(dir "${WORK}/${layer}")
  file(REMOVE_RECURSE "${dir}")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${dir}" -G "${GENERATOR}"
            -DWHEELTWIN_LAYERS=${layer} -DWHEELTWIN_BUILD_TESTS=ON -DWHEELTWIN_BUILD_BENCH=ON
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCH "wheeltwin layers: [^\n]*" built "${out}")
  if(NOT rc EQUAL 0)
    list(APPEND failed "${layer}")
    message(STATUS "WHEELTWIN_LAYERS=${layer}: configure failed:\n${err}")
  else()
    message(STATUS "WHEELTWIN_LAYERS=${layer}: ${built}")
  endif()
  file(REMOVE_RECURSE "${dir}")
endforeach()
if(failed)
  message(FATAL_ERROR "layer subsets that do not configure: ${failed}")
endif()
