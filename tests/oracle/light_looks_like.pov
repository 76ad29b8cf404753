// Tests: looks_like: the object moves to the light's location, then its own modifiers apply (the scale here moves it again), it casts no shadow for any light, and it moves with the light: the light's own transforms, a declared light placed twice, a light inside a transformed union.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 3, -11> look_at <0, 2, 0> right x*4/3 }
#declare Bulb = sphere { 0, 0.25 pigment { rgb <1, 0.9, 0.5> } finish { ambient 1 diffuse 0 } }
light_source { <-3, 4, -2> rgb 0.6 looks_like { Bulb scale <1, 1.2, 1> } }
#declare Lamp = light_source { <0, 2.5, 0> rgb <0.4, 0.5, 0.6>
  looks_like { box { -0.2, 0.2 pigment { rgb <0.5, 0.8, 1> } finish { ambient 1 } } rotate 30*y } }
light_source { Lamp translate <2, 0, 1> }
object { Lamp translate <-1, 0.3, 2> }
union {
  light_source { <0, 0, 0> rgb 0.3 looks_like { Bulb } }
  sphere { <0, -0.6, 0>, 0.3 pigment { rgb <0.9, 0.3, 0.2> } }
  translate <1.5, 2.4, -1.5>
}
plane { y, 0 pigment { checker rgb 0.8 rgb 0.4 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.3, 0.8, 0.4> } }
