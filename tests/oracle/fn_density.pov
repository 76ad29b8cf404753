// Tests: [inc] the function pattern as a media density: an emitting and absorbing cloud whose density is a user function (f_sphere and f_noise3d from functions.inc) with a density_map.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -4.3> look_at <0, 0, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#include "functions.inc"
plane { z, 2.1 pigment { checker rgb 0.9, rgb <0.2, 0.3, 0.6> scale 0.53 } }
sphere { 0, 1.25
  hollow
  pigment { rgbt 1 }
  interior {
    media {
      emission <0.9, 0.5, 0.2>
      absorption <0.3, 0.6, 0.9>
      method 3 intervals 1 samples 12 jitter 0
      density {
        function { -f_sphere(x, y, z, 1.05) * 0.8 + f_noise3d(x * 3, y * 3, z * 3) * 0.3 }
        density_map { [0 rgb 0] [0.4 rgb 0.6] [1 rgb 1.4] }
      }
    }
  }
}
