wcmps_add_plugin(wcmps_gate gate.cpp)
