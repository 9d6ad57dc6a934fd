# The artificial viscosity on approaching pairs (not in the paper), a step hook.
wcmps_builtin_plugin(wcmps_artificial_viscosity plugin.cpp)
