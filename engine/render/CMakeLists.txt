# periskin_render: the OpenGL 3.3 core renderer of a SceneView, its GL contexts
# (EGL headless, GLFW window), offscreen framebuffers and golden-image comparison.
#
# GL functions are called directly through glvnd's libOpenGL (no loader library):
# libOpenGL dispatches to whichever context is current, EGL or GLX.
# The sim layer's SceneView is a header only: periskin_sim is not linked.
periskin_add_layer(render
  SOURCES
    camera.cpp
    camera_clamp.cpp
    draw_order.cpp
    framebuffer.cpp
    gl.cpp
    gl_context.cpp
    image.cpp
    mesh.cpp
    picking.cpp
    render_options.cpp
    renderer.cpp
    shader_program.cpp
    shader_source.cpp
    window.cpp
  DEPS core
  PUBLIC_LIBS OpenGL::OpenGL OpenGL::EGL glfw)
