// Tests: [CSG] merge, difference and intersection of many children (each holds a tree over its children): a glass merge of overlapping spheres, a difference with a nested union and a rotated box among its holes, an intersection of nine half-spaces and a sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.11, 3.3, -7.4> look_at <0.03, 0.2, 0> angle 50 }
light_source { <-5.3, 8.1, -4.7> rgb 1 }
light_source { <4.9, 3.3, -6.1> rgb 0.35 }
plane { y, -1.01 pigment { checker rgb 0.85 rgb 0.25 scale 0.63 } }
// a row of overlapping glass spheres: no inner surfaces
merge {
  #declare K = 0;
  #while (K < 10)
    sphere { <-2.7 + K * 0.27, 1.45 + 0.13 * sin(K * 1.3), 0.6>, 0.31 + 0.03 * K }
    #declare K = K + 1;
  #end
  pigment { rgbf <0.95, 0.9, 1, 0.85> }
  finish { phong 0.7 }
  interior { ior 1.4 }
}
// a slab with holes, one of them a union of two spheres
difference {
  box { <-3.01, -1.01, -2.03>, <0.99, -0.39, 0.01> }
  #declare K = 0;
  #while (K < 11)
    cylinder { <-2.7 + mod(K, 4) * 0.9, -2, -1.7 + floor(K / 4) * 0.7>,
               <-2.7 + mod(K, 4) * 0.9, 2, -1.7 + floor(K / 4) * 0.7>, 0.17 }
    #declare K = K + 1;
  #end
  union { sphere { <0.53, -0.39, -1.03>, 0.33 } sphere { <0.53, -0.39, -0.43>, 0.23 } }
  box { <-0.2, -0.2, -0.2>, <0.2, 0.2, 0.2> rotate <0, 37, 21> translate <-1.77, -0.39, -0.33> }
  pigment { rgb <0.3, 0.55, 0.9> }
  finish { specular 0.4 roughness 0.03 }
}
// a gem cut by nine planes
intersection {
  sphere { 0, 1.1 }
  #declare K = 0;
  #while (K < 9)
    plane { <sin(K * 0.698), 0.35 + 0.1 * mod(K, 2), cos(K * 0.698)>, 0.83 }
    #declare K = K + 1;
  #end
  translate <1.93, 0.1, -0.47>
  pigment { rgb <0.9, 0.5, 0.2> }
  finish { phong 0.5 reflection 0.15 }
}
