# Where each light's shadow maps look (CPU only, no Vulkan): used by
# engine/render's shadow pass and by the reflection module's own.
add_library(specular_lighting shadow_frusta.cpp)
target_link_libraries(specular_lighting PUBLIC specular_base specular_shader_shared glm::glm)
