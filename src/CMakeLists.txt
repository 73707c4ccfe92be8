# The twin's layers, each a folder with its own CMakeLists.txt; data flows
# scenario -> sim (with contact) -> run -> batch/tune -> render; cli is the thin front end.
# common (number text, random streams, temp files, child processes) is shared by the twin's
# layers; input (files and strict YAML) by the twin and the chair's runtime
add_subdirectory(common)
add_subdirectory(input)
# gains (the gains file format) is shared by the twin and the chair's runtime: always built.
add_subdirectory(gains)
foreach(layer IN LISTS WHEELTWIN_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
