// Tests: [inc] functions.inc's internal functions made of noise: f_noise3d, f_snoise3d, f_noise_generator (generators 1-3), f_ridge, f_ridged_mf (in an isosurface) and f_hetero_mf, with fractional octaves (f_ridged_mf keeps the exponents of its first call in POV-Ray, so both calls share H, lacunarity and octaves).
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 3 }
camera { location <0.2, 1.1, -5.1> look_at <0, 0.05, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
light_source { <4.1, 2.3, -3.3> rgb 0.4 }
#include "functions.inc"
#declare M = color_map { [0 rgb <0.1, 0.1, 0.5>] [0.5 rgb <0.9, 0.6, 0.2>] [1 rgb <1, 1, 0.9>] }
sphere { <-1.6, 0.75, 0>, 0.7
  pigment { function { f_noise3d(x * 3.1, y * 3.1, z * 3.1) * 0.5 + (f_snoise3d(x * 7, y * 7, z * 7) * 0.25 + 0.25) } color_map { M } }
}
sphere { <0, 0.75, 0>, 0.7
  pigment { function { select(y, f_noise_generator(x * 4, y * 4, z * 4, 1), select(x, f_noise_generator(x * 4, y * 4, z * 4, 2), f_noise_generator(x * 4, y * 4, z * 4, 7))) } color_map { M } }
}
sphere { <1.6, 0.75, 0>, 0.7
  pigment { function { f_ridge(x * 2, y * 2, z * 2, 2.1, 4.5, 0.5, 0.4, 0.6, 2) * 0.5 + 0.5 } color_map { M } }
}
sphere { <-1.6, -0.75, 0>, 0.7
  pigment { function { f_hetero_mf(x * 2, y * 2, z * 2, 0.6, 2.1, 5.3, 0.4, 1, 2) * 0.4 + 0.3 } color_map { M } }
}
isosurface {
  function { f_sphere(x, y, z, 0.55) - f_ridged_mf(x * 2, y * 2, z * 2, 0.7, 2, 4, 1, 2, 1) * 0.08 }
  contained_by { box { -0.8, 0.8 } }
  max_gradient 5
  pigment { function { f_ridged_mf(x * 3, y * 3, z * 3, 0.7, 2, 4, 0.9, 1.5, 3) * 0.5 } color_map { M } }
  translate <0, -0.75, 0>
}
sphere { <1.6, -0.75, 0>, 0.7
  pigment { function { f_hetero_mf(x * 3, y * 3, z * 3, 0.4, 2, 4, 0.6, 0, 3) * 0.3 + 0.4 } color_map { M } }
}
plane { y, -1.5 pigment { rgb 0.7 } }
