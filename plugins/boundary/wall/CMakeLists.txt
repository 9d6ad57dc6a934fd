# Solid walls of ghost particles and the Coulomb friction hook of the walls with a friction coefficient.
wcmps_builtin_plugin(wcmps_wall plugin.cpp wall.cpp coulomb_friction.cpp)
