wcmps_add_plugin(wcmps_periodic periodic.cpp)
