# Compiles every GLSL shader below a folder with glslc (dependency tracking through depfiles, so editing an
# included header rebuilds its users) and validates the SPIR-V with spirv-val. Output keeps the file name:
# src/passes/lighting/lighting.frag -> shaders/lighting.frag.spv. Shader names must be unique. SPIR-V 1.5
# (--target-env=vulkan1.2): the same modules serve Vulkan 1.3 devices and 1.2 ones (see gpu/device_features.h).
function(salamander_add_shaders target source_dir output_dir)
  file(GLOB_RECURSE shader_sources CONFIGURE_DEPENDS
    ${source_dir}/*.vert ${source_dir}/*.frag ${source_dir}/*.comp)
  set(outputs)
  foreach(source ${shader_sources})
    get_filename_component(name ${source} NAME)
    set(output ${output_dir}/${name}.spv)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${output_dir}
      COMMAND ${GLSLC} --target-env=vulkan1.2 -O -g -I ${CMAKE_SOURCE_DIR}/shaders -MD -MF ${output}.d
              -o ${output} ${source}
      COMMAND ${SPIRV_VAL} --target-env vulkan1.2 --scalar-block-layout ${output}
      DEPENDS ${source}
      DEPFILE ${output}.d
      COMMENT "glslc ${name}"
      VERBATIM)
    list(APPEND outputs ${output})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
