// Tests: uv_mapping on boxes scaled by negative factors: while a box has only been scaled and moved, POV-Ray scales its corners in the scene's frame and swaps those a negative factor reverses, so the unfolded-cube net is laid out unmirrored in the scene's frame (x flipped, y and z flipped together, a flip after a translation); once a box is rotated, later scales, negative ones too, go into its transform and mirror the net (a flip after a rotation, flips on both sides of one).
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <3.1, 4.2, -6.3> look_at <0.07, 0.3, 0.11> angle 47 }
light_source { <5.3, 10.1, -8.2> rgb 1 }
light_source { <-6.1, 3.3, -4.7> rgb 0.3 }
#declare T = texture { uv_mapping pigment { checker rgb <1, 0.2, 0.1>, rgb <0.1, 0.3, 1> scale <0.1, 0.07, 1> translate 0.013 } }
box { <-1, -1, -1>, <1, 1, 1> texture { T } scale <-1, 1, 1> translate <-1.3, 0, 0> }
box { <-1, -1, -1>, <0.5, 1, 0.2> texture { T } scale <1, -0.5, -1> translate <1.3, 0, 0> }
box { <-1, -1, -1>, <1, 1, 1> texture { T } translate <0.2, 0, 0> scale <-1, 1, 1.1> translate <0.4, -0.8, -2.2> }
box { <-1, -1, -1>, <1, 1, 1> texture { T } rotate 20*y scale <-1, 1, 1> translate <0, 0, 3> }
box { <-1, -1, -1>, <1, 1, 1> texture { T } scale <-1, 1, 1> rotate 10*y scale <1, -1, 1> translate <0, 2.2, 2> }
