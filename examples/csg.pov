// Constructive solid geometry with spheres and planes only: a glass bowl (a hollowed sphere cut
// by a plane) holding marbles, a lens (intersection of two spheres), a bitten ball (difference)
// and a snowman-like merge of transparent spheres without inner surfaces.
//
// Render:  snell  +Iexamples/csg.pov +Ocsg.png +W640 +H480 +A0.3
//     or:  povray +Iexamples/csg.pov +Ocsg.png +W640 +H480 +A0.3 -D
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 }

camera {
  location <0.5, 4.2, -8.5>
  right x*image_width/image_height
  look_at <0, 0.8, 0>
  angle 44
}

background { rgb <0.6, 0.7, 0.85> }
light_source { <-5, 10, -7> rgb 1 }
light_source { <7, 6, -4> rgb 0.3 }

// Bowl: a sphere minus a slightly smaller one, with the top cut off by a plane.
difference {
  sphere { <0, 1.2, 0>, 1.2 }
  sphere { <0, 1.2, 0>, 1.1 }
  plane { -y, -1.5 }
  pigment { rgbf <0.85, 0.95, 1, 0.85> }
  finish { ambient 0 diffuse 0.1 specular 0.7 roughness 0.005 reflection { 0.03, 0.6 fresnel } }
  interior { ior 1.5 }
}
#declare S = seed(7);
#for (I, 0, 5)
  sphere { <0.45*cos(I*pi/3), 0.5, 0.45*sin(I*pi/3)>, 0.22 pigment { rgb <rand(S), rand(S), rand(S)> } finish { phong 0.8 } }
#end

// Lens: the common part of two spheres, stood on its edge.
intersection {
  sphere { <0, 0, -1.3>, 1.5 }
  sphere { <0, 0, 1.3>, 1.5 }
  rotate y*30
  translate <-2.6, 0.9, 0.5>
  pigment { rgbf <0.9, 1, 0.9, 0.9> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.6 }
}

// A ball with a bite out of it; the cut surface takes the cutter's texture.
difference {
  sphere { <2.6, 0.8, 0.4>, 0.8 pigment { rgb <0.9, 0.15, 0.1> } }
  sphere { <2.1, 1.3, -0.2>, 0.6 pigment { rgb <1, 0.95, 0.8> } }
  finish { phong 0.5 }
}

// Merged transparent spheres: one smooth shell, no walls inside.
merge {
  sphere { <1.1, 0.45, -2.0>, 0.45 }
  sphere { <1.1, 1.05, -2.0>, 0.32 }
  sphere { <1.1, 1.45, -2.0>, 0.2 }
  pigment { rgbf <0.6, 0.8, 1, 0.8> }
  finish { ambient 0.05 diffuse 0.2 phong 0.6 }
  interior { ior 1.3 }
}

plane { y, 0 pigment { checker rgb 0.9 rgb <0.5, 0.45, 0.4> scale 0.6 } }
