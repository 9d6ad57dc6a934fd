wcmps_add_plugin(wcmps_newtonian newtonian.cpp)
