// Tests: POV-Ray's hollow rule: media draws only along rays inside nothing but hollow objects (a non-hollow container shows none, a hollow one inside a non-hollow glass none either), and nested hollow containers add their media.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -7> look_at <0, 1, 0> right x*4/3 }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
sphere { <-2, 1, 0>, 0.9 pigment { rgbt 1 } interior { media { emission <0.6, 0.2, 0> } } }
sphere { <0, 1, 0>, 0.9 pigment { rgbt 1 } hollow interior { media { emission <0, 0.3, 0.6> } } }
sphere { <0, 1, 0>, 0.5 pigment { rgbt 1 } hollow interior { media { absorption 2 } } }
sphere { <2, 1, 0>, 0.9 pigment { rgbt 1 }
  interior { ior 1.0 } }
sphere { <2, 1, 0>, 0.6 pigment { rgbt 1 } hollow interior { media { emission <0.6, 0.6, 0> } } }
