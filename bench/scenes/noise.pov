// noise.pov: a noise-heavy scene, where the time goes into POV-Ray's noise:
// turbulent marble, granite, wood and agate on every object, and a
// noise-based normal on every object too (bumps, dents, wrinkles; issue 14).
// Each pattern runs six (the floor seven) octaves of turbulence per hit and
// granite six noises of its own, for every camera ray and reflection; each
// normal one vector noise (bumps), a noise and a vector noise (dents) or ten
// vector noises (wrinkles) more.
//
// Render:  povray +Ibench/scenes/noise.pov +W1024 +H768 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/noise.pov +W1024 +H768 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -11> look_at <0, 0.8, 0> angle 55 }
light_source { <-6, 10, -8> rgb 1 }
light_source { <7, 6, -4> rgb 0.4 }
background { rgb <0.45, 0.55, 0.7> }

plane { y, -1
	pigment { marble turbulence 1.2 octaves 7 scale 1.5
		color_map { [0 rgb <0.9, 0.88, 0.82>] [0.7 rgb <0.55, 0.5, 0.45>] [1 rgb <0.2, 0.18, 0.15>] } }
	normal { bumps 0.3 scale 0.25 }
	finish { diffuse 0.7 specular 0.2 } }

#declare Marble = pigment { marble turbulence 0.9 scale 0.6 rotate z*30
	color_map { [0 rgb <0.95, 0.95, 0.9>] [0.6 rgb <0.6, 0.62, 0.7>] [1 rgb <0.1, 0.1, 0.2>] } }
#declare Granite = pigment { granite scale 1.5
	color_map { [0 rgb 0.15] [0.35 rgb <0.6, 0.5, 0.45>] [0.6 rgb <0.8, 0.75, 0.7>] [1 rgb 1] } }
#declare Wood = pigment { wood turbulence 0.08 octaves 4 scale 0.12 rotate x*85
	color_map { [0 rgb <0.85, 0.55, 0.25>] [0.5 rgb <0.6, 0.35, 0.12>] [1 rgb <0.35, 0.18, 0.05>] } }
#declare Agate = pigment { agate agate_turb 0.8 scale 0.8 }

#declare Bumps = normal { bumps 0.5 scale 0.15 }
#declare Dents = normal { dents 0.8 scale 0.3 }
#declare Wrinkles = normal { wrinkles 0.4 scale 0.5 }

#declare I = 0;
#while (I < 12)
	#declare A = I * 30;
	#if (mod(I, 4) = 0) #declare P = Marble;
	#elseif (mod(I, 4) = 1) #declare P = Granite;
	#elseif (mod(I, 4) = 2) #declare P = Wood;
	#else #declare P = Agate;
	#end
	#if (mod(I, 3) = 0) #declare N = Bumps;
	#elseif (mod(I, 3) = 1) #declare N = Dents;
	#else #declare N = Wrinkles;
	#end
	sphere { 0, 0.9
		pigment { P translate <I * 1.7, 0, I * 0.3> }
		normal { N translate <I * 1.7, 0, I * 0.3> }
		finish { phong 0.4 phong_size 40 }
		translate <3.6, 0, 0> rotate y*A translate <0, -0.1, 2> }
	#declare I = I + 1;
#end
box { <-1.2, -1, -1.2>, <1.2, 1.4, 1.2>
	pigment { granite turbulence 0.3 scale 2 color_map { [0 rgb 0.05] [0.4 rgb <0.5, 0.2, 0.1>] [1 rgb <0.9, 0.7, 0.5>] } }
	normal { dents 0.6 scale 0.4 }
	rotate y*25 translate <0, 0, 2> }
sphere { <0, 2.6, 2>, 1.2 pigment { Wood } normal { bumps 0.2 scale 0.1 } finish { phong 0.5 } }
