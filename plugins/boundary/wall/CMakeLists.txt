# Solid walls of ghost particles (boxes, segments, cylinders, terrains) and the Coulomb friction hook of the walls with a friction coefficient.
wcmps_builtin_plugin(wcmps_wall plugin.cpp wall.cpp cylinder_wall.cpp terrain_wall.cpp coulomb_friction.cpp)
