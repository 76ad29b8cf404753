// Tests: uv_mapping beyond plain pigments: a normal { uv_mapping } (bumps and a slope pattern bent in uv space), a texture { uv_mapping } with its finish, a texture_map whose entries use uv_mapping pigments, a uv_mapping texture_map pattern, layered textures with a uv_mapping layer over a world-space one, a pigment_map entry with uv_mapping, and shapes without uv (cylinder, plane) where POV-Ray takes the world x and y.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.21, 3.4, -7.2> look_at <0.13, 0.63, 0.1> angle 55 }
light_source { <-4.3, 9.7, -7.1> rgb 1 }
light_source { <6.7, 4.1, -3.3> rgb 0.35 }
#declare Check = pigment { checker rgb <1, 0.95, 0.7>, rgb <0.15, 0.2, 0.55> scale <1/10.3, 1/5.1, 1> translate 0.013 }
plane { y, -0.61 pigment { uv_mapping checker rgb 0.65, rgb 0.45 scale 0.77 translate 0.031 } }
sphere { 0, 0.8 pigment { rgb <0.9, 0.7, 0.4> } normal { uv_mapping bumps 0.6 scale 0.031 } finish { phong 0.7 } rotate 30 * y translate <-2.3, 0.3, 0.1> }
sphere { 0, 0.8 pigment { rgb <0.5, 0.8, 0.9> } normal { uv_mapping gradient x 1.5 scale 0.061 } finish { phong 0.7 } rotate <10, -40, 0> translate <-0.6, 0.3, -1.1> }
sphere { 0, 0.8 texture { uv_mapping pigment { Check } finish { phong 0.5 specular 0.3 } } rotate <0, 70, -12> translate <1.1, 0.3, -1.1> }
sphere { 0, 0.8
  texture { gradient y texture_map {
    [0.3 pigment { uv_mapping Check } finish { phong 0.4 }]
    [0.7 pigment { uv_mapping gradient x colour_map { [0 rgb <1, 0.2, 0.1>] [1 rgb <0.1, 0.3, 1>] } } ] }
    scale 1.6 translate -0.8 * y }
  rotate <0, -25, 0> translate <2.5, 0.3, 0.2> }
box { <-0.6, -0.6, -0.6>, <0.6, 0.6, 0.6>
  texture { uv_mapping checker texture { pigment { rgb <0.9, 0.2, 0.1> } } texture { pigment { rgb <0.95, 0.9, 0.8> } finish { phong 0.8 } } scale 0.0731 }
  rotate <0, 33, 0> translate <0.7, 0, 1.4> }
torus { 0.5, 0.2 pigment { rgb <0.2, 0.6, 0.3> } rotate <80, 0, 0> translate <-1.3, 0.4, 1.6> }
sphere { 0, 0.55
  texture { pigment { rgb <0.1, 0.3, 0.8> } }
  texture { pigment { uv_mapping checker rgbt <1, 1, 1, 1>, rgb <1, 0.8, 0.2> scale 0.0713 } }
  rotate 40 * x translate <-2.2, 1.7, 1.2> }
sphere { 0, 0.55
  pigment { gradient y pigment_map { [0.4 rgb <0.6, 0.1, 0.5>] [0.6 uv_mapping Check ] } translate -0.5 * y }
  rotate <20, 50, 0> translate <2.3, 1.8, 1.4> }
cylinder { <0, 0, 0>, <0, 1.3, 0>, 0.35 pigment { uv_mapping checker rgb 1, rgb <0.7, 0.2, 0.2> scale 0.2131 } translate <-0.1, -0.6, 2.9> }
