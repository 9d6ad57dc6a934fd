wcmps_add_plugin(wcmps_wall wall.cpp)
