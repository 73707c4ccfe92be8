# benchmarks: each folder one concern; every benchmark prints ratios measured in one process
foreach(b twin contact controllers render batch runtime memory)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}/CMakeLists.txt)
    add_subdirectory(${b})
  endif()
endforeach()
