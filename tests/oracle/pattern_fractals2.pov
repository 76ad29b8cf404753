// Tests: the fractal patterns beyond pattern_fractals.pov: mandel with exponents 3, 4 and 7, julia with 3, 4 and 6, magnet 1 julia, magnet 2 mandel, magnet 2 julia (with interior and exterior types). One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
#declare M = color_map { [0 rgb <0,0,0.2>] [0.3 rgb <0.2,0.9,0.3>] [0.6 rgb <0.9,0.8,0.1>] [1 rgb 1] }
#macro Tile(I, J, P) box { <-3.98 + I*2.6667, 2.98 - (J+1)*1.98, 0>, <-3.98 + I*2.6667 + 2.6267, 2.98 - J*1.98 - 0.04, 1> pigment { P } finish { ambient 1 diffuse 0 } } #end
Tile(0, 0, pigment { mandel 25 exponent 3 color_map { M } scale 0.75 translate <-2.66, 2, 0> })
Tile(1, 0, pigment { mandel 25 exponent 4 interior 1, 1 color_map { M } scale 0.75 translate <0.013, 2, 0> })
Tile(2, 0, pigment { mandel 20 exponent 7 exterior 6, 0.3 color_map { M } scale 0.75 translate <2.66, 2, 0> })
Tile(0, 1, pigment { julia <0.4, 0.3>, 30 exponent 3 color_map { M } scale 0.7 translate <-2.66, 0, 0> })
Tile(1, 1, pigment { julia <0.48, 0.13>, 30 exponent 4 exterior 7, 6 color_map { M } scale 0.7 translate <0.013, 0, 0> })
Tile(2, 1, pigment { julia <-0.61, 0.41>, 25 exponent 6 interior 4, 2 color_map { M } scale 0.7 translate <2.66, 0, 0> })
Tile(0, 2, pigment { magnet 1 julia <0.6, 0.4>, 30 color_map { M } scale 0.8 translate <-2.66, -2, 0> })
Tile(1, 2, pigment { magnet 2 mandel 30 color_map { M } scale 0.6 translate <0.4, -2, 0> })
Tile(2, 2, pigment { magnet 2 julia <1.2, 0.3> 25 exterior 8, 5 color_map { M } scale 0.7 translate <2.66, -2, 0> })
