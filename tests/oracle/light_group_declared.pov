// Tests: [CSG] a declared light_group placed twice (each copy with its own light, moved with it) and inside a declared union placed once more.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.2, -6.3> look_at <0, 0.6, 0.4> }
light_source { <-4.3, 7.1, -3.9> rgb <0.3, 0.3, 0.3> }
plane { y, 0 pigment { rgb 0.8 } }
#declare G = light_group {
  light_source { <1.1, 2.3, -2.2> rgb <1, 0.3, 0.2> }
  sphere { <0, 0.7, 0.3>, 0.7 pigment { rgb 1 } }
  global_lights
}
object { G translate x * -1.6 }
object { G translate x * 1.7 rotate y * 10 }
#declare U = union { object { G } sphere { <0, 0.3, -1.5>, 0.3 pigment { rgb 1 } } }
object { U translate <0.1, 0, 1.9> }
