// Shared by the ray-count cases: sphere A is lit and diffuse (shadow rays),
// sphere B is self-lit (ambient 1, diffuse 0: no light sampling at all) and
// is what the cases turn into a mirror or glass. A is in front of B's
// refracted rays and invisible to reflected ones, so switching B's effect on
// changes only that effect's own counter.
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -6> look_at <0, 0.5, 0> }
background { rgb <0.1, 0.1, 0.2> }
#ifndef (B_Texture)
  #declare B_Texture = texture { pigment { rgb <0.3, 0.5, 1> } finish { ambient 1 diffuse 0 } }
#end
#ifndef (B_Interior)
  #declare B_Interior = interior { ior 1 }
#end
#ifndef (Light_Mods)
  #declare Light_Mods = 0;
#end
light_source {
  <4, 8, -6>, rgb 1
  #if (Light_Mods = 1) shadowless #end
  #if (Light_Mods = 2) area_light <1, 0, 0>, <0, 0, 1>, 3, 3 #end
  #if (Light_Mods = 3) projected_through { sphere { <2, 4.5, -3.6>, 1.7 } } #end
  #if (Light_Mods = 4) area_light <1, 0, 0>, <0, 0, 1>, 3, 3 area_illumination #end
}
sphere { <2.2, 0.5, -1.5>, 0.5
  texture { pigment { rgb <1, 0.5, 0.3> } finish { diffuse 0.6 } }
  no_reflection
}
sphere { <-1.2, 0.5, 0>, 0.7 texture { B_Texture } interior { B_Interior } }
