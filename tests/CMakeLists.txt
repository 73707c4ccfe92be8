include(GoogleTest)
find_package(GTest REQUIRED)

# one test executable per folder; each folder's CMakeLists.txt says what it links
foreach(area model ${WHEELTWIN_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# the mutation suite across layers (scenario, batch, tune, runtime): needs them all
if(TARGET wheeltwin_batch AND TARGET wheeltwin_tune AND TARGET wheeltwin-controller)
  add_subdirectory(robustness)
endif()

# the architecture check (include graph against link graph): needs the layers' targets only
add_subdirectory(architecture)
