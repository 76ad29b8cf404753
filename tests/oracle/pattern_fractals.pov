// pattern_fractals.pov: mandel, julia and magnet 1 mandel with interior and exterior types.
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,0.02,0>, <-1.35333,2.98,1> pigment { mandel 30 scale 1.2 translate <-0.5,0,0> } finish { ambient 1 diffuse 0 } }
box { <-1.31333,0.02,0>, <1.31333,2.98,1> pigment { julia <0.353,0.288>, 40 color_map {[0 rgb 0][1 rgb 1]} scale 0.8 } finish { ambient 1 diffuse 0 } }
box { <1.35333,0.02,0>, <3.98,2.98,1> pigment { mandel 25 interior 1, 1 exterior 6, 0.2 color_map {[0 rgb 0][1 rgb 1]} scale 1.2 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-1.35333,-0.02,1> pigment { magnet 1 mandel 20 color_map {[0 rgb 0][1 rgb 1]} scale 0.6 translate <1,0,0> } finish { ambient 1 diffuse 0 } }
box { <-1.31333,-2.98,0>, <1.31333,-0.02,1> pigment { mandel 50 exterior 7, 5 color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <1.35333,-2.98,0>, <3.98,-0.02,1> pigment { julia <-0.8,0.156>, 60 exterior 8, 10 interior 3, 1 color_map {[0 rgb 0][1 rgb 1]} scale 0.8 } finish { ambient 1 diffuse 0 } }
