# GLAD2 OpenGL 3.3 core loader, generated at build time by Debian's python3-glad (`glad`), into the build tree.
# One loader serves every context kind: gladLoadGL(OSMesaGetProcAddress) offscreen, gladLoadGL(glfwGetProcAddress)
# in a window: linking libGL (glvnd) instead would bind every gl* call to it and draw nothing under OSMesa, and
# ImGui's own loader fails there too (render/CMakeLists.txt). Provides the static library `modemorph_glad`, whose include
# directory holds <glad/gl.h> and <KHR/khrplatform.h>.
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "GLAD2 generator (Debian package python3-glad)")

set(MODEMORPH_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(MODEMORPH_GLAD_EXTENSIONS "GL_KHR_debug,GL_ARB_debug_output")
add_custom_command(
  OUTPUT ${MODEMORPH_GLAD_DIR}/include/glad/gl.h ${MODEMORPH_GLAD_DIR}/include/KHR/khrplatform.h
         ${MODEMORPH_GLAD_DIR}/src/gl.c
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3
          --extensions=${MODEMORPH_GLAD_EXTENSIONS} --out-path ${MODEMORPH_GLAD_DIR} c
  COMMENT "Generating the GLAD2 OpenGL 3.3 core loader"
  VERBATIM)

add_library(modemorph_glad STATIC ${MODEMORPH_GLAD_DIR}/src/gl.c ${MODEMORPH_GLAD_DIR}/include/glad/gl.h)
target_include_directories(modemorph_glad SYSTEM PUBLIC ${MODEMORPH_GLAD_DIR}/include)
set_target_properties(modemorph_glad PROPERTIES POSITION_INDEPENDENT_CODE ON C_STANDARD 99)
# ${CMAKE_DL_LIBS}: gl.c may reference dlopen through its optional built-in loader.
target_link_libraries(modemorph_glad PUBLIC ${CMAKE_DL_LIBS})
