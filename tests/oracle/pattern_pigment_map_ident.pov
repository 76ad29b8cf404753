// pattern_pigment_map_ident.pov: a #declared pigment_map used by name, and an average
// pigment_map whose first entry leaves out its weight (1).
#version 3.7;
#declare PM = pigment_map { [0 rgb 1] [1 checker rgb 0 rgb <1,0,0> scale 0.2] }
camera { location <0,2,-3> look_at 0 }
light_source { <2,4,-3> rgb 1 }
plane { y, 0 pigment { bozo pigment_map { PM } } }
sphere { <0,0.5,0>, 0.5 pigment { average pigment_map { [gradient x] [2 rgb <0,0,1>] } } }
