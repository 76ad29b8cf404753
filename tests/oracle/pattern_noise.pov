// pattern_noise.pov: bozo with noise_generator 1, 2 and 3, turbulence with octaves/omega/lambda, and the noise patterns (marble, wood, granite, agate, spotted, wrinkles, dents, bumps).
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,1.02,0>, <-2.02,2.98,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.3 noise_generator 1 } finish { ambient 1 diffuse 0 } }
box { <-1.98,1.02,0>, <-0.02,2.98,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.3 noise_generator 2 } finish { ambient 1 diffuse 0 } }
box { <0.02,1.02,0>, <1.98,2.98,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.3 noise_generator 3 } finish { ambient 1 diffuse 0 } }
box { <2.02,1.02,0>, <3.98,2.98,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.3 turbulence 0.5 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-0.98,0>, <-2.02,0.98,1> pigment { marble color_map {[0 rgb 0][1 rgb 1]} turbulence 1 scale 0.5 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-0.98,0>, <-0.02,0.98,1> pigment { wood color_map {[0 rgb 0][1 rgb 1]} turbulence 0.1 scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <0.02,-0.98,0>, <1.98,0.98,1> pigment { granite color_map {[0 rgb 0][1 rgb 1]} scale 2 } finish { ambient 1 diffuse 0 } }
box { <2.02,-0.98,0>, <3.98,0.98,1> pigment { agate color_map {[0 rgb 0][1 rgb 1]} scale 0.5 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-2.02,-1.02,1> pigment { spotted color_map {[0 rgb 0][1 rgb 1]} scale 0.2 turbulence 0.3 octaves 3 omega 0.7 lambda 3 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-2.98,0>, <-0.02,-1.02,1> pigment { wrinkles color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <0.02,-2.98,0>, <1.98,-1.02,1> pigment { dents color_map {[0 rgb 0][1 rgb 1]} scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,-2.98,0>, <3.98,-1.02,1> pigment { bumps color_map {[0 rgb 0][1 rgb 1]} scale 0.2 noise_generator 3 turbulence <0.3,0.5,0> } finish { ambient 1 diffuse 0 } }
