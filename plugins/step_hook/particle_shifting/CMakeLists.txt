# Particle shifting (Lind et al. 2012, with Skillen et al.'s step-sized coefficient), a step hook.
wcmps_builtin_plugin(wcmps_particle_shifting plugin.cpp)
