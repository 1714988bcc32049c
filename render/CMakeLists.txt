# diaphane_render: the OpenGL 4.5 renderer. libepoxy loads GL, so the same code runs on a raw EGL
# context (headless: tests, CLI) and on a QOpenGLWidget's context; no Qt is needed here and Qt
# Widgets is never included (tests/core_layering checks it).

# Every shader file, embedded in the library by cmake/EmbedShaders.cmake. Stage files (.vert,
# .frag, .comp) include the .glsl files with `#include "name"` (ShaderSource.h).
set(DIAPHANE_SHADER_FILES
    camera.glsl
    cells.glsl
    chandrasekhar.glsl
    classification.glsl
    clipping.glsl
    compositing.glsl
    cut.glsl
    empty_space.glsl
    fluence.glsl
    frame.glsl
    fullscreen.vert
    label.glsl
    light_volume.glsl
    light_volume_build.comp
    lights.glsl
    phong.glsl
    present.frag
    primary_ray.glsl
    projection.glsl
    random.glsl
    ray_box.glsl
    raycast.glsl
    raycast_minip.frag
    raycast_mip.frag
    raycast_fluence.frag
    raycast_phong.frag
    raycast_shadow.frag
    raycast_templates.frag
    raycast_templates_cached.frag
    raycast_unlit.frag
    shade.glsl
    shadow.glsl
    stats.glsl
    template_data.glsl
    templates.glsl
    tone_mapping.glsl
    transmittance_sweep.comp
    volume.glsl
    work.glsl
)
set(DIAPHANE_SHADER_DIR ${PROJECT_SOURCE_DIR}/resources/shaders)
set(shader_paths ${DIAPHANE_SHADER_FILES})
list(TRANSFORM shader_paths PREPEND ${DIAPHANE_SHADER_DIR}/)

# constants.glsl is generated from core/SharedConstants.h (one definition for C++ and GLSL).
add_executable(write_shader_constants tools/WriteShaderConstants.cpp)
target_include_directories(write_shader_constants PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
set(DIAPHANE_GENERATED_SHADER_DIR ${CMAKE_CURRENT_BINARY_DIR}/shaders)
set(generated_constants ${DIAPHANE_GENERATED_SHADER_DIR}/constants.glsl)
add_custom_command(
    OUTPUT ${generated_constants}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${DIAPHANE_GENERATED_SHADER_DIR}
    COMMAND write_shader_constants ${generated_constants}
    DEPENDS write_shader_constants ${PROJECT_SOURCE_DIR}/core/include/core/SharedConstants.h
    COMMENT "Writing constants.glsl from core/SharedConstants.h"
    VERBATIM)

set(embedded ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
add_custom_command(
    OUTPUT ${embedded}
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${DIAPHANE_SHADER_DIR}
            -DGENERATED_DIR=${DIAPHANE_GENERATED_SHADER_DIR}
            "-DFILES=${DIAPHANE_SHADER_FILES}" "-DGENERATED_FILES=constants.glsl"
            -DOUTPUT=${embedded} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
    DEPENDS ${shader_paths} ${generated_constants} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
    COMMENT "Embedding shaders from resources/shaders"
    VERBATIM)

add_library(diaphane_render STATIC
    src/ClassificationTable.cpp
    src/EglOffscreenContext.cpp
    src/GlBuffer.cpp
    src/GlDebugLog.cpp
    src/GlErrors.cpp
    src/GlFramebuffer.cpp
    src/GlProgram.cpp
    src/GlQuery.cpp
    src/GlTexture.cpp
    src/GlVertexArray.cpp
    src/GpuClassification.cpp
    src/GpuCutMask.cpp
    src/GpuFluence.cpp
    src/GpuTransmittanceSweep.cpp
    src/ShaderBlocks.cpp
    src/GpuLightVolume.cpp
    src/GpuPrograms.cpp
    src/GpuRayCaster.cpp
    src/GpuTemplates.cpp
    src/GpuVolume.cpp
    src/OffscreenRender.cpp
    src/ProgressiveRefinement.cpp
    src/ShaderSource.cpp
    ${embedded}
)
target_include_directories(diaphane_render
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(diaphane_render
    PUBLIC diaphane_core PkgConfig::EPOXY
    PRIVATE diaphane_warnings)

# For tests that validate the shader files themselves.
set(DIAPHANE_SHADER_FILES ${DIAPHANE_SHADER_FILES} PARENT_SCOPE)
set(DIAPHANE_SHADER_DIR ${DIAPHANE_SHADER_DIR} PARENT_SCOPE)
set(DIAPHANE_GENERATED_SHADER_DIR ${DIAPHANE_GENERATED_SHADER_DIR} PARENT_SCOPE)
