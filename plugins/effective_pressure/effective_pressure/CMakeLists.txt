# The effective-pressure models of Sec. 3.2.1 (static, smoothed dynamic, submerged static,
# submerged dynamic), one file each, registered by one plugin.
wcmps_add_plugin(wcmps_effective_pressure
  plugin.cpp
  static.cpp
  smoothed_dynamic.cpp
  submerged_static.cpp
  submerged_dynamic.cpp)
