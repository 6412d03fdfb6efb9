# base: see README.md.
sil_add_layer(sil_base angle.cpp param_check.cpp safe_write.cpp settings.cpp sha256.cpp text.cpp)
target_link_libraries(sil_base PUBLIC Eigen3::Eigen)
