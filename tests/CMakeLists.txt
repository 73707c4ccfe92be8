include(GoogleTest)
find_package(GTest REQUIRED)

# one test executable per folder; each folder's CMakeLists.txt says what it links. A folder
# whose tests link layers above its own is built when those layers are (WHEELTWIN_LAYERS).
set(WHEELTWIN_TESTS_NEED_contact sim)
set(WHEELTWIN_TESTS_NEED_sim run)
set(WHEELTWIN_TESTS_NEED_deploy run)
set(WHEELTWIN_TESTS_NEED_faults batch)
set(WHEELTWIN_TESTS_NEED_render batch)
set(WHEELTWIN_TESTS_NEED_cli cli)
set(areas model ${WHEELTWIN_LAYERS})
list(REMOVE_DUPLICATES areas)
foreach(area IN LISTS areas)
  wheeltwin_layers_built(built ${WHEELTWIN_TESTS_NEED_${area}})
  if(built AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# the mutation suite across layers (scenario, batch, tune, runtime): needs them all
if(TARGET wheeltwin_batch AND TARGET wheeltwin_tune AND TARGET wheeltwin-controller)
  add_subdirectory(robustness)
endif()

# the architecture check (include graph against link graph): needs the layers' targets only
add_subdirectory(architecture)
