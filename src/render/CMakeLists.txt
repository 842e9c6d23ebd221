# modemorph_render: OpenGL 3.3 core drawing of skeletons; a window (GLFW) or offscreen (OSMesa) back end.
# No ImGui here.
file(GLOB MODEMORPH_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(MODEMORPH_RENDER_SOURCES)
  add_library(modemorph_render STATIC ${MODEMORPH_RENDER_SOURCES})
  target_link_libraries(modemorph_render PUBLIC modemorph_core PRIVATE modemorph_flags)
endif()
