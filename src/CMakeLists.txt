# The twin's layers, each a folder with its own CMakeLists.txt; data flows
# scenario -> sim (with contact) -> run -> batch/tune -> render; cli is the thin front end.
foreach(layer IN LISTS WHEELTWIN_LAYERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
