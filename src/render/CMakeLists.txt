# Off-screen rendering of runs (OSMesa + MuJoCo's mjr_* renderer), videos through the ffmpeg
# CLI, PNG frames through libpng, and figures through gnuplot.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(wheeltwin_render
  csv_table.cpp
  run_record.cpp
  osmesa_context.cpp
  png_writer.cpp
  video_encoder.cpp
  camera_rig.cpp
  scene_decor.cpp
  hud.cpp
  frame_renderer.cpp
  render_options.cpp
  synthetic_run.cpp
  render_runs.cpp
  figures.cpp
  framing.cpp
  nice_axis.cpp
  render_profile.cpp
  encoder_thread.cpp)
target_include_directories(wheeltwin_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wheeltwin_render PUBLIC mujoco::mujoco
  PRIVATE PkgConfig::OSMESA PNG::PNG nlohmann_json::nlohmann_json wheeltwin_common)
target_compile_options(wheeltwin_render PRIVATE ${WHEELTWIN_WARNINGS})
