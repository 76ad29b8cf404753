// Tests: a height_field from a function pigment of agate with turbulence (sampled while parsing), coloured by slope with altitude as advanced/landscape.pov has it, and one of bozo.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 2 }
camera { location <3.0, 2.3, 0.9> direction y sky z up z right x*4/3 look_at <0, 0, 0.1> angle 40 }
light_source { <1.0, 4.0, 1.3>*100000 color rgb <1.5, 1.4, 1.1> }
height_field {
  function 60, 60 {
    pigment {
      agate
      color_map { [0.0 color rgb 0.0] [0.3 color rgb 0.2] [0.7 color rgb 0.8] [1.0 color rgb 1.0] }
      warp { turbulence 0.01 }
      scale 5 translate <1.8, -6.7, 0> translate <3, 3, 0> scale 1/6
    }
  }
  smooth
  rotate -90*x
  scale <3, 3, -0.4>
  translate <-3, -1.5, 0>
  pigment { slope { -z*0.8 altitude z } color_map { [0 rgb <1, 0, 0>] [0.5 rgb <0, 1, 0>] [1 rgb <0, 0, 1>] } }
}
height_field {
  function 40, 40 { pigment { bozo scale 0.27 } }
  rotate -90*x
  scale <2, 2, -0.3>
  translate <0.2, -1.2, 0>
  pigment { rgb <0.9, 0.8, 0.6> }
}
