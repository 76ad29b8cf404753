// Tests: a union turned inside out (subtracted in a difference, or given `inverse`) keeps only its outer surface, as POV-Ray turns an inverted union into the intersection of its inverted children; subtracted twice it is a union again, inner surfaces and all.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0, 0> angle 60 }
light_source { <5, 10, -10> rgb 1 }
light_source { <-5, 3, -10> rgb 0.4 }
#declare Pair = union { sphere { <-0.3, 0, -1>, 0.7 } sphere { <0.3, 0, -1>, 0.7 } }
difference { box { -1, 1 } object { Pair } pigment { rgb <1, 0.8, 0.6> } translate -2.2 * x }
intersection { box { -1, 1 } object { Pair inverse } pigment { rgb <0.6, 0.8, 1> } }
difference {
  box { -1, 1 }
  difference { box { <-0.9, -0.9, -1.1>, <0.9, 0.9, 0.5> } object { Pair translate <0, 0, 0.3> } }
  pigment { rgb <0.8, 1, 0.6> } translate 2.2 * x
}
