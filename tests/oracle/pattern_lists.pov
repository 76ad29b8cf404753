// pattern_lists.pov: list patterns with colours and pigments (cubic, hexagon, checker, brick), crackle forms and metrics, every wave type, frequency and phase.
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,1.52,0>, <-2.02,2.98,1> pigment { cubic rotate <20,30,0> } finish { ambient 1 diffuse 0 } }
box { <-1.98,1.52,0>, <-0.02,2.98,1> pigment { hexagon rgb 1, rgb 0.5 scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <0.02,1.52,0>, <1.98,2.98,1> pigment { checker pigment { bozo scale 0.1 } pigment { gradient y color_map {[0 rgb <1,0,0>][1 rgb <0,0,1>]} } scale 0.4 } finish { ambient 1 diffuse 0 } }
box { <2.02,1.52,0>, <3.98,2.98,1> pigment { brick rgb 0.2 rgb <1,0.5,0> scale 0.03 } finish { ambient 1 diffuse 0 } }
box { <-3.98,0.02,0>, <-2.02,1.48,1> pigment { crackle solid color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <-1.98,0.02,0>, <-0.02,1.48,1> pigment { crackle form <1,0,0> metric 1 offset 0.1 color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <0.02,0.02,0>, <1.98,1.48,1> pigment { crackle metric 3 color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,0.02,0>, <3.98,1.48,1> pigment { cells turbulence 0.3 scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-1.48,0>, <-2.02,-0.02,1> pigment { gradient x sine_wave color_map {[0 rgb 0][1 rgb 1]} scale 0.5 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-1.48,0>, <-0.02,-0.02,1> pigment { gradient x triangle_wave frequency 2 color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <0.02,-1.48,0>, <1.98,-0.02,1> pigment { gradient x scallop_wave phase 0.3 color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <2.02,-1.48,0>, <3.98,-0.02,1> pigment { gradient x cubic_wave color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-2.02,-1.52,1> pigment { gradient x poly_wave 3 color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <-1.98,-2.98,0>, <-0.02,-1.52,1> pigment { gradient y ramp_wave frequency -1.5 color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <0.02,-2.98,0>, <1.98,-1.52,1> pigment { granite noise_generator 1 color_map {[0 rgb 0][1 rgb 1]} scale 2 } finish { ambient 1 diffuse 0 } }
box { <2.02,-2.98,0>, <3.98,-1.52,1> pigment { wood color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
