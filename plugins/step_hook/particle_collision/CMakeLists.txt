# The DPC collision term (Jandaghian, Krimi & Shakibaeinia 2021; not in the paper), a step hook.
wcmps_builtin_plugin(wcmps_particle_collision plugin.cpp)
