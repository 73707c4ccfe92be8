# The twin's layers, each a folder with its own CMakeLists.txt; data flows
# scenario -> sim (with contact) -> run -> batch/tune -> render; cli is the thin front end.
# common (number text, random streams, temp files, child processes) is shared by the twin's
# layers. The chair's software (controllers/: input, gains, runtime) is added before src/.
add_subdirectory(common)
foreach(layer IN LISTS WHEELTWIN_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
