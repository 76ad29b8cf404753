// pattern_maps.pov: pigment_map, average, two-colour colour_map entries, the default colour map of each pattern.
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,1.02,0>, <-2.02,2.98,1> pigment { gradient x pigment_map { [0 rgb <1,0,0>] [0.5 checker rgb 1 rgb 0 scale 0.1] [1 bozo scale 0.1] } scale 2 translate -x } finish { ambient 1 diffuse 0 } }
box { <-1.98,1.02,0>, <-0.02,2.98,1> pigment { average pigment_map { [1 gradient x] [2 gradient y color_map {[0 rgb <0,0,1>][1 rgb <1,1,0>]}] } scale 0.5 } finish { ambient 1 diffuse 0 } }
box { <0.02,1.02,0>, <1.98,2.98,1> pigment { bozo color_map { [0.0 0.3 color rgb 0 color rgb 0.5] [0.3 0.6 color red 1 color blue 1] [0.6 1 color rgbt <1,1,1,0.5> color rgb 1] } scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,1.02,0>, <3.98,2.98,1> pigment { bozo scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-0.98,0>, <-2.02,0.98,1> pigment { marble scale 0.3 turbulence 0.5 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-0.98,0>, <-0.02,0.98,1> pigment { wood scale 0.1 } finish { ambient 1 diffuse 0 } }
box { <0.02,-0.98,0>, <1.98,0.98,1> pigment { agate } finish { ambient 1 diffuse 0 } }
box { <2.02,-0.98,0>, <3.98,0.98,1> pigment { radial } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-2.02,-1.02,1> pigment { brick } finish { ambient 1 diffuse 0 } }
box { <-1.98,-2.98,0>, <-0.02,-1.02,1> pigment { checker } finish { ambient 1 diffuse 0 } }
box { <0.02,-2.98,0>, <1.98,-1.02,1> pigment { mandel 20 scale 1.5 } finish { ambient 1 diffuse 0 } }
box { <2.02,-2.98,0>, <3.98,-1.02,1> pigment { gradient x frequency 3 color_map { [0.3 rgb <1,0,0>] [0.3 rgb <0,1,0>] [0.7 rgb <0,1,0>] [0.7 rgb <0,0,1>] } } finish { ambient 1 diffuse 0 } }
