# Mesh import through assimp: any assimp-readable file to a MuJoCo-ready OBJ.
find_package(assimp REQUIRED)

add_library(wheeltwin_mesh
  triangle_mesh.cpp
  mesh_writers.cpp
  vertex_clustering.cpp
  mesh_import.cpp)
target_include_directories(wheeltwin_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wheeltwin_mesh PRIVATE assimp::assimp wheeltwin_input)
target_compile_options(wheeltwin_mesh PRIVATE ${WHEELTWIN_WARNINGS})

# the generator of the chair's visual meshes, built on this library
add_subdirectory(${WHEELTWIN_SOURCE_DIR}/tools/make_chair_assets
  ${CMAKE_BINARY_DIR}/tools/make_chair_assets)
