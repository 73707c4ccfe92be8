# make_chair_assets: procedural source assets of the default chair, imported through
# wheeltwin_mesh. `cmake --build <dir> --target chair_meshes` regenerates models/meshes/.
add_executable(make_chair_assets main.cpp shapes.cpp)
target_link_libraries(make_chair_assets PRIVATE wheeltwin_mesh)
target_compile_options(make_chair_assets PRIVATE ${WHEELTWIN_WARNINGS})
add_custom_target(chair_meshes
  COMMAND make_chair_assets --sources ${CMAKE_CURRENT_BINARY_DIR}/chair_sources
          --out ${WHEELTWIN_SOURCE_DIR}/models/meshes
  DEPENDS make_chair_assets
  COMMENT "Generating the chair's visual meshes into models/meshes")
