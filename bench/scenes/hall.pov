// Two facing mirror walls with a row of coloured spheres between them: the
// reflections go on to max_trace_level, so most rays are secondary. The
// walls are planes, objects no bounding box can hold.
//
// Render:  povray +Ibench/scenes/hall.pov +W640 +H480 +A0.3 -J -D
//     or:  snell  +Ibench/scenes/hall.pov +W640 +H480 +A0.3 -J
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera {
  location <0.3, 1.5, -5>
  right x*image_width/image_height
  look_at <-0.2, 1, 3>
  angle 60
}
background { rgb <0.55, 0.6, 0.7> }
light_source { <0, 5, -3> rgb 1 }

#declare Glass = finish { ambient 0 diffuse 0.05 reflection 0.92 }
plane { x, -2.5 pigment { rgb <0.9, 0.95, 1> } finish { Glass } }
plane { -x, -2.5 pigment { rgb <0.9, 0.95, 1> } finish { Glass } }
plane { y, 0
  pigment { checker rgb 0.8 rgb 0.2 scale 0.5 }
  finish { ambient 0.1 diffuse 0.7 }
}

sphere { <-1.2, 0.5, 0>, 0.5 pigment { rgb <0.9, 0.2, 0.1> } finish { phong 0.7 } }
sphere { < 0.0, 0.5, 1>, 0.5 pigment { rgb <0.1, 0.8, 0.2> } finish { phong 0.7 } }
sphere { < 1.2, 0.5, 2>, 0.5 pigment { rgb <0.2, 0.3, 0.9> } finish { phong 0.7 } }
sphere { < 0.6, 1.6, 0.5>, 0.35 pigment { rgb <0.9, 0.8, 0.1> } finish { phong 0.7 reflection 0.3 } }
