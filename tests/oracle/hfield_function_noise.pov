// Tests: a height_field sampled while parsing from a function and a pigment that use noise (granite, bozo): the noise tables are built before the samples are taken, so the field is not flat.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1, 2, -1.5> look_at <1, 0, 0.5> }
light_source { <5, 10, -5> rgb 1 }
height_field { function 60, 60 { pigment { granite scale 0.3 colour_map { [0 rgb 0] [1 rgb 1] } } }
  scale <1, 0.3, 1> pigment { rgb 1 } }
#declare F = function { pattern { bozo scale 0.2 } }
height_field { function 60, 60 { F(x, y, z) } scale <1, 0.3, 1> translate x * 1.1 pigment { rgb <1, 0.8, 0.6> } }
