// Tests: thick text seen at an angle, so the walls of straight and curved
// contour pieces show, lit from the side; scaled, rotated and moved text,
// and text laid flat on the floor seen from above.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <3.1, 3.3, -4.1> look_at <1.7, 0.25, 0.3> angle 58 }
light_source { <-7.3, 8.9, -4.1> rgb 1 }
light_source { <9.7, 3.1, -6.3> rgb 0.5 }
plane { y, -0.8 pigment { checker rgb 0.85 rgb 0.4 scale 0.61 } }
text { ttf "timrom.ttf" "Sog&" 1.5, 0
	pigment { rgb <0.95, 0.6, 0.25> } finish { phong 0.5 phong_size 30 }
	scale <1.1, 1.1, 0.9> rotate <-12, 28, 4> translate <-0.3, -0.2, 0.2> }
text { ttf "cyrvetic.ttf" "@%8" 2.5, 0
	pigment { rgb <0.35, 0.6, 1> } finish { specular 0.4 }
	scale 0.7 rotate y * -35 translate <2.6, -0.75, 0.8> }
text { ttf "crystal.ttf" "OB" 0.3, 0
	pigment { rgb <0.5, 0.95, 0.5> } rotate x * 90 translate <0.4, -0.49, -1.6> }
