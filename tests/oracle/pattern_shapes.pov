// pattern_shapes.pov: boxed, planar, spherical, cylindrical, onion, radial, leopard, quilted, cells, crackle, spiral1, spiral2, waves, ripples, square, triangular.
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,1.52,0>, <-2.02,2.98,1> pigment { boxed color_map {[0 rgb 0][1 rgb 1]} scale 1 } finish { ambient 1 diffuse 0 } }
box { <-1.98,1.52,0>, <-0.02,2.98,1> pigment { planar color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <0.02,1.52,0>, <1.98,2.98,1> pigment { spherical color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <2.02,1.52,0>, <3.98,2.98,1> pigment { cylindrical color_map {[0 rgb 0][1 rgb 1]} } finish { ambient 1 diffuse 0 } }
box { <-3.98,0.02,0>, <-2.02,1.48,1> pigment { onion color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <-1.98,0.02,0>, <-0.02,1.48,1> pigment { radial frequency 6 } finish { ambient 1 diffuse 0 } }
box { <0.02,0.02,0>, <1.98,1.48,1> pigment { leopard color_map {[0 rgb 0][1 rgb 1]} scale 0.1 } finish { ambient 1 diffuse 0 } }
box { <2.02,0.02,0>, <3.98,1.48,1> pigment { quilted color_map {[0 rgb 0][1 rgb 1]} scale 0.3 control0 0.2 control1 0.8 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-1.48,0>, <-2.02,-0.02,1> pigment { cells color_map {[0 rgb 0][1 rgb 1]} scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-1.48,0>, <-0.02,-0.02,1> pigment { crackle color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <0.02,-1.48,0>, <1.98,-0.02,1> pigment { spiral1 3 color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,-1.48,0>, <3.98,-0.02,1> pigment { spiral2 5 color_map {[0 rgb 0][1 rgb 1]} scale 0.4 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-2.02,-1.52,1> pigment { waves color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-2.98,0>, <-0.02,-1.52,1> pigment { ripples color_map {[0 rgb 0][1 rgb 1]} scale 0.3 frequency 2 } finish { ambient 1 diffuse 0 } }
box { <0.02,-2.98,0>, <1.98,-1.52,1> pigment { square scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,-2.98,0>, <3.98,-1.52,1> pigment { triangular scale 0.3 } finish { ambient 1 diffuse 0 } }
