// Tests: POV-Ray 1's texture syntax (#version 2.0): pigment items loose in a texture (colours and colour identifiers, marble and wood keeping a ramp wave, granite, bozo with a colour_map, gradient, checker with two colours, agate, turbulence, octaves, omega and lambda), normal items (bumps, dents, ripples and waves with an amount, frequency and phase on the normal), ior and refraction moved to the interior, over declared textures and beside pigment and finish blocks.
#version 2.0;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.4, -6.5> look_at <0, 0.8, 0> }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 4, -3> color rgb 0.5 }
#declare Gold = color rgb <0.9, 0.7, 0.2>;
#declare T = texture { pigment { color rgb <0.2, 0.5, 0.9> } finish { phong 0.6 } }
plane { y, 0 texture { checker color rgb <0.8, 0.7, 0.5> color rgb <0.3, 0.4, 0.6> scale 0.7 translate 0.013 ambient 0.2 } }
plane { z, 5 texture { gradient x color_map { [0 color rgb <1, 0.3, 0.2>] [0.5 color rgb <0.2, 1, 0.3>] [1 color rgb <0.2, 0.3, 1>] } scale 1.7 translate 0.011 } }
sphere { <-2.6, 0.8, 0.3>, 0.8 texture { marble turbulence 0.6 color_map { [0 color rgb 1] [1 color rgb <0.3, 0.1, 0.1>] } scale 0.6 } }
sphere { <-0.9, 0.8, 0.1>, 0.8 texture { wood color_map { [0 color rgb <0.9, 0.6, 0.3>] [1 color rgb <0.4, 0.2, 0.1>] } turbulence 0.1 octaves 3 omega 0.6 lambda 2.5 scale 0.15 rotate x*80 } }
sphere { <0.8, 0.8, 0.2>, 0.8 texture { granite color_map { [0 color rgb 0.1] [0.6 color rgb <0.7, 0.6, 0.5>] [1 color rgb 1] } scale 1.3 phong 0.5 } }
sphere { <2.5, 0.8, 0.3>, 0.8 texture { color Gold bumps 0.6 scale 0.2 metallic reflection 0.2 } }
sphere { <-1.8, 2.3, 1.3>, 0.65 texture { T dents 0.8 scale 0.15 } }
sphere { <0, 2.4, 1.5>, 0.65 texture { pigment { color rgb <0.9, 0.9, 0.9> } ripples 0.7 frequency 3 phase 0.2 scale 0.5 } }
sphere { <1.8, 2.3, 1.3>, 0.65 texture { bozo color_map { [0 color rgb <0.9, 0.2, 0.2>] [1 color rgb <0.2, 0.2, 0.9>] } scale 0.3 waves 0.5 finish { phong 0.8 } } }
sphere { <-0.3, 0.45, -1.8>, 0.45 texture { color rgbf <1, 1, 1, 0.9> ior 1.5 refraction 0.7 } }
sphere { <1.3, 0.4, -1.9>, 0.4 texture { agate scale 0.4 } }
