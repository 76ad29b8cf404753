// Tests: declared pigments, finishes, textures and materials shared by many objects and changed by some (transform, pigment, finish, layers, object copies): each change applies to that use only, never to the declaration or the other uses.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8.3> look_at <0, 1.4, 0> angle 55 }
light_source { <-5, 10, -8> rgb 1 }
background { rgb <0.3, 0.4, 0.5> }
#declare P = pigment { checker rgb 1 rgb <1, 0.1, 0.1> scale 0.31 translate <0.013, 0.017, 0.011> }
#declare F = finish { phong 0.5 }
#declare T = texture { pigment { P rotate 20*y } finish { F } }
#declare T2 = texture { T scale 1.7 }
#declare T3 = texture { pigment { gradient x colour_map { [0 rgb 0.1] [1 rgb <0.1, 0.9, 0.2>] } translate 0.013*x } finish { ambient 0.3 } }
  texture { pigment { rgbt <1, 1, 1, 0.7> } }
#declare M = material { texture { T } interior { ior 1.2 } }
#declare O = sphere { 0, 0.45 texture { T } }
// row 1: a declared texture, changed in each use
sphere { <-3, 0.5, 0>, 0.45 texture { T } }
sphere { <-2, 0.5, 0>, 0.45 texture { T2 } }
sphere { <-1, 0.5, 0>, 0.45 texture { T scale 0.5 } }
sphere { < 0, 0.5, 0>, 0.45 texture { T } translate 0.3*x }
sphere { < 1, 0.5, 0>, 0.45 texture { T pigment { P scale 2.3 } } }
sphere { < 2, 0.5, 0>, 0.45 texture { T finish { F phong_size 5 diffuse 0.3 } } }
sphere { < 3, 0.5, 0>, 0.45 texture { T3 } }
// row 2: layers, materials, object copies
sphere { <-3, 1.5, 0>, 0.45 texture { T3 rotate 45*z } }
sphere { <-2, 1.5, 0>, 0.45 material { M scale 0.23 } }
sphere { <-1, 1.5, 0>, 0.45 material { M } }
object { O translate <0, 1.5, 0> }
object { O scale 0.8 translate <1, 1.5, 0> pigment { P } }
object { O translate <2, 1.5, 0> rotate 10*y }
sphere { <3, 1.5, 0>, 0.45 pigment { P } pigment { P rotate 45*x } finish { F } finish { ambient 0 } }
// row 3: the declarations again, after all of the above
sphere { <-3, 2.5, 0>, 0.45 }
sphere { <-2, 2.5, 0>, 0.45 pigment { P } scale 1.1 }
sphere { <-1, 2.5, 0>, 0.45 texture { T } texture { T3 } scale 0.9 }
union { sphere { <0, 2.5, 0>, 0.3 } sphere { <0.35, 2.5, 0>, 0.3 texture { T } } texture { T2 } rotate 5*z }
sphere { <1, 2.5, 0>, 0.45 pigment { P } }
sphere { <2, 2.5, 0>, 0.45 pigment { checker pigment { P }, pigment { P scale 0.5 } scale 0.53 } }
sphere { <3, 2.5, 0>, 0.45 material { M } }
object { O translate <0, 3.4, 0> }
plane { y, -0.001 pigment { P scale 2.1 } }
