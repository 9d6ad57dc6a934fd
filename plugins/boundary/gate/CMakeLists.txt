wcmps_builtin_plugin(wcmps_gate gate.cpp)
