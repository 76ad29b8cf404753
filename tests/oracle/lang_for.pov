// Tests: nested #for loops (with a fractional and a negative step) building a grid of spheres of varying size and colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 3.3, -3.9> look_at <0, 0, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#for (X, -2, 2)
  #for (Z, 2.25, -0.75, -0.75)
    sphere { <X*1.05, 0.3, Z>, 0.12 + 0.05*(X + 2) pigment { rgb <(X + 2)/4, (Z + 0.75)/3, 0.5> } }
  #end
#end
// After a #for the counter holds the first value past the end.
sphere { <X - 5.5, 1.6, 2.3>, 0.3 pigment { rgb <0.9, 0.9, 0.2> } }
plane { y, 0 pigment { rgb 0.7 } }
