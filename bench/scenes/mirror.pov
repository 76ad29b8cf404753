// bench copy of examples/mirror.pov (commit 9049c49), frozen so that
// benchmark figures stay comparable when the example is retouched.
// A chrome sphere reflecting a red glossy sphere on a checkered floor, lit by three lights
// (a warm key light, a cool fill light and a dim back light), each casting its own shadow.
//
// Render:  snell  +Iexamples/mirror.pov +Omirror.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/mirror.pov +Omirror.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

camera {
  location <2.6, 2.2, -6.8>
  right x*image_width/image_height
  look_at <0.2, 0.9, 0>
  angle 42
}

background { rgb <0.55, 0.7, 0.9> }

light_source { <-6, 9, -7> rgb <1.0, 0.92, 0.8> }
light_source { <7, 5, -5> rgb <0.25, 0.3, 0.45> }
light_source { <1, 6, 9> rgb <0.25, 0.25, 0.25> }

// The mirror: almost no pigment of its own, so what you see is what it reflects.
sphere {
  <-0.4, 1.2, 0.6>, 1.2
  pigment { rgb <0.06, 0.06, 0.07> }
  finish { ambient 0 diffuse 0.1 specular 0.9 roughness 0.005 reflection { 0.85 metallic 0.3 } }
}

// The sphere being reflected.
sphere {
  <1.9, 0.7, -0.9>, 0.7
  pigment { rgb <0.85, 0.08, 0.05> }
  finish { ambient 0.05 diffuse 0.7 phong 0.8 phong_size 60 }
}

plane {
  y, 0
  pigment { checker rgb <0.92, 0.9, 0.85> rgb <0.08, 0.09, 0.12> scale 1.1 }
  finish { ambient 0.05 diffuse 0.75 reflection 0.08 }
}
