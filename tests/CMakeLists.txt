include(GoogleTest)
find_package(GTest REQUIRED)

# one test executable per folder; each folder's CMakeLists.txt says what it links
foreach(area support sim scenario contact run batch tune render mesh runtime cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
