// Tests: light sources inside a declared union belong to it: none is lit where it is declared, each placement adds its own, moved by the placement's transforms (interior/media/media2.pov's ring of spots).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -9> look_at <0, 0.5, 0> right x*4/3 }
#declare Spot = light_source { <0, 0, 0> rgb <1, 0.9, 0.7> spotlight point_at <0, -1, 0> radius 12 falloff 20 }
#declare Lamp = union {
  object { Spot rotate 20*z }
  light_source { <0, 0, 0> rgb <0.3, 0.4, 0.8> spotlight point_at <0, -1, 0.4> radius 8 falloff 15 }
  sphere { <0, 0.4, 0>, 0.2 pigment { rgb <1, 0.9, 0.5> } finish { ambient 1 } no_shadow }
}
object { Lamp translate <-2, 3, 0> }
object { Lamp rotate 40*y translate <2, 2.5, 1> }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
sphere { <0, 0.8, 0.5>, 0.8 pigment { rgb <0.3, 0.8, 0.4> } }
