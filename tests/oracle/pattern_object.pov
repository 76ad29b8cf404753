// Tests: the object pattern: inside/outside a declared CSG object (pigments as its list, then the default colours), a textured sphere object, an object transformed with the pattern, as a normal list and as a texture list.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 1.9, -4.6> look_at <0, 0.1, 0> angle 55 }
light_source { <-5.3, 8.1, -6.7> rgb 1 }
light_source { <6.1, 3.3, -2.9> rgb 0.4 }
#declare Blob = union { sphere { <0.2, 0, 0.3>, 0.55 } box { <-0.7, -0.2, -0.7>, <0.1, 0.4, 0.4> rotate 30*y } cylinder { <-1, 0, 0.9>, <1, 0, -0.9>, 0.13 } }
plane { y, -1.01
  pigment { object { Blob scale 1.7 translate <0.013, -1, 0.3>
    pigment { checker rgb <0.8, 0.7, 0.6> rgb <0.5, 0.45, 0.4> scale 0.3 },
    pigment { rgb <0.2, 0.4, 0.8> } } } }
sphere { <-1.3, 0.02, 0.4>, 0.85
  pigment { object { sphere { 0, 0.5 scale <1, 2.6, 1> texture { pigment { rgb 1 } } } } rotate 40*z translate <-1.3, 0.02, 0.4> }
  finish { phong 0.5 } }
sphere { <0.6, 0.02, 0.5>, 0.85
  pigment { rgb <0.8, 0.75, 0.6> }
  normal { object { Blob normal { bumps 0.8 scale 0.05 }, normal { granite 0.3 scale 0.5 } } translate <0, 0.3, -0.3> } }
sphere { <0.2, -0.55, -1.5>, 0.45
  texture { object { torus { 0.4, 0.15 rotate 70*x }
      texture { pigment { rgb <0.9, 0.9, 0.2> } finish { phong 0.7 } },
      texture { pigment { rgb <0.2, 0.4, 0.9> } finish { reflection 0.3 } } }
    rotate <0, 20, 0> translate <0.1, -0.5, -1.4> } }
