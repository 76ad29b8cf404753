// pattern_warps.pov: warps: turbulence, repeat (offset, flip), black_hole (repeat, turbulence, inverse), cylindrical, spherical, toroidal, planar, and warps mixed with transforms.
// One tile per pattern, ambient only, so the picture is the pattern value.
#version 3.7;
camera { orthographic location <0,0,-10> look_at <0,0,0> right x*8 up y*6 }
box { <-3.98,1.02,0>, <-2.02,2.98,1> pigment { checker rgb 1 rgb 0 warp { turbulence 0.5 } scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <-1.98,1.02,0>, <-0.02,2.98,1> pigment { checker rgb 1 rgb 0 warp { turbulence <0.3,0.6,0> octaves 2 omega 0.8 lambda 3 } scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <0.02,1.02,0>, <1.98,2.98,1> pigment { gradient x color_map {[0 rgb 0][1 rgb 1]} warp { repeat x*0.3 flip x } scale 1 } finish { ambient 1 diffuse 0 } }
box { <2.02,1.02,0>, <3.98,2.98,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.2 warp { repeat y*0.5 offset <0.2,0,0.3> } } finish { ambient 1 diffuse 0 } }
box { <-3.98,-0.98,0>, <-2.02,0.98,1> pigment { checker rgb 1 rgb 0 scale 0.2 warp { black_hole <0,0,0>, 0.8 strength 1.5 falloff 1 } } finish { ambient 1 diffuse 0 } }
box { <-1.98,-0.98,0>, <-0.02,0.98,1> pigment { checker rgb 1 rgb 0 scale 0.1 warp { black_hole <0.2,0.2,0>, 0.3 repeat <0.7,0.7,0> turbulence <0.2,0.2,0> inverse } } finish { ambient 1 diffuse 0 } }
box { <0.02,-0.98,0>, <1.98,0.98,1> pigment { gradient x color_map {[0 rgb 0][1 rgb 1]} warp { cylindrical } scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <2.02,-0.98,0>, <3.98,0.98,1> pigment { checker rgb 1 rgb 0 warp { spherical orientation <0,1,0> dist_exp 1 } scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <-3.98,-2.98,0>, <-2.02,-1.02,1> pigment { checker rgb 1 rgb 0 warp { toroidal major_radius 0.5 dist_exp 0.5 } scale 0.2 } finish { ambient 1 diffuse 0 } }
box { <-1.98,-2.98,0>, <-0.02,-1.02,1> pigment { checker rgb 1 rgb 0 warp { planar y, 0.3 } scale 0.3 } finish { ambient 1 diffuse 0 } }
box { <0.02,-2.98,0>, <1.98,-1.02,1> pigment { bozo color_map {[0 rgb 0][1 rgb 1]} scale 0.3 turbulence 0.5 warp { turbulence 0.2 } rotate z*20 warp { repeat x*0.4 } } finish { ambient 1 diffuse 0 } }
box { <2.02,-2.98,0>, <3.98,-1.02,1> pigment { marble color_map {[0 rgb 0][1 rgb 1]} turbulence 0.8 warp { turbulence 0.3 } scale 0.4 } finish { ambient 1 diffuse 0 } }
