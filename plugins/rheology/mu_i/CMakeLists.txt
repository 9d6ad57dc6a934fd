wcmps_builtin_plugin(wcmps_mu_i mu_i.cpp)
# The exponential regularisation and the yield-stress clamp are the viscoplastic plugin's headers.
target_include_directories(wcmps_mu_i PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
