// A small stage lit by three coloured spotlights (red, green, blue) whose pools overlap into
// cyan, magenta, yellow and white on the floor; each spot has its own radius, falloff and
// tightness. A dim shadowless fill keeps the unlit parts from going black.
//
// Render:  snell  +Iexamples/spotlights.pov +Ospotlights.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/spotlights.pov +Ospotlights.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 }

camera {
  location <0, 4.5, -8>
  right x*image_width/image_height
  look_at <0, 0.6, 0.5>
  angle 48
}

background { rgb 0.02 }
light_source { <0, 8, -10> rgb 0.06 shadowless }

#declare Target = <0, 0, 0.6>;
light_source { <-4, 6, -2> rgb <1, 0.1, 0.1> spotlight point_at Target + <-0.6, 0, 0> radius 14 falloff 22 tightness 2 }
light_source { < 4, 6, -2> rgb <0.1, 1, 0.1> spotlight point_at Target + < 0.6, 0, 0> radius 14 falloff 22 tightness 2 }
light_source { < 0, 7,  4> rgb <0.15, 0.25, 1> spotlight point_at Target + < 0, 0, -0.7> radius 12 falloff 24 tightness 0 }

sphere { <0, 0.7, 0.6>, 0.7 pigment { rgb 0.9 } finish { phong 0.6 phong_size 40 } }
sphere { <-1.3, 0.35, -0.4>, 0.35 pigment { rgb 0.9 } finish { specular 0.6 roughness 0.02 } }
sphere { < 1.3, 0.35, -0.4>, 0.35 pigment { rgb 0.9 } finish { reflection 0.5 } }

plane { y, 0 pigment { rgb 0.85 } finish { diffuse 0.9 } }
plane { z, 4 pigment { rgb 0.7 } }
