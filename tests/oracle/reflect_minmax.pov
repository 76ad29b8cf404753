// Tests: reflection block: {a}, {min, max} varying with angle, and {min, max falloff 3}.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.2, 2.3, -6.4> look_at <0, 0.8, 0> }
background { rgb <0.3, 0.5, 0.8> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
sphere { <-2.2, 0.9, 0>, 0.9 pigment { rgb <0.6, 0.3, 0.1> } finish { reflection { 0.6 } }  }
sphere { < 0.0, 0.9, 0>, 0.9 pigment { rgb <0.2, 0.5, 0.2> } finish { reflection { 0.05, 0.9 } }  }
sphere { < 2.2, 0.9, 0>, 0.9 pigment { rgb <0.2, 0.3, 0.6> } finish { reflection { 0.05, 0.9 falloff 3 } }  }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.1 scale 1.31 translate <0.13, 0, 0.29> } }
