// The effects benchmark's one scene (see run.py): nine spheres on a checker
// floor under one shadowless light, matte finishes. Each switch, passed as
// Declare=Name=value, writes one coefficient into the scene; a switch that
// is not declared leaves its keyword out altogether. So Declare=Reflection=0
// writes `reflection 0`: the effect is present but zero (a "dead" effect).
//
//   Shadows=1      the light casts shadows (otherwise it is shadowless)
//   NoShadow=1     every object is no_shadow
//   Area=n         area_light with n x n lights (give Shadows=1 too)
//   Reflection=r   reflection r
//   Fresnel=r      reflection { 0, r fresnel }
//   Phong=p        phong p phong_size 60
//   Specular=s     specular s roughness 0.01
//   Metallic=m     metallic m
//   Brilliance=b   brilliance b
//   Emission=e     emission e
//   Filter=f       the spheres' pigment has filter f
//   Transmit=t     the spheres' pigment has transmit t
//   Ior=n          the spheres' interior has ior n
//   Fade=d         ... and fade_distance d fade_power 2
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 50 right x*image_width/image_height }
background { rgb <0.2, 0.3, 0.5> }

light_source { <-5, 8, -6>, rgb 1
  #ifndef (Shadows) shadowless #end
  #ifdef (Area) area_light <2, 0, 0>, <0, 0, 2>, Area, Area #end
}

#declare F = finish {
  ambient 0.15 diffuse 0.7
  #ifdef (Reflection) reflection Reflection #end
  #ifdef (Fresnel) reflection { 0, Fresnel fresnel } #end
  #ifdef (Phong) phong Phong phong_size 60 #end
  #ifdef (Specular) specular Specular roughness 0.01 #end
  #ifdef (Metallic) metallic Metallic #end
  #ifdef (Brilliance) brilliance Brilliance #end
  #ifdef (Emission) emission Emission #end
}
#declare C = <0.9, 0.5, 0.3>;
#declare P = pigment {
  #ifdef (Filter) rgbf <C.x, C.y, C.z, Filter>
  #else #ifdef (Transmit) rgbt <C.x, C.y, C.z, Transmit>
  #else rgb C #end #end
}
#declare I = interior {
  #ifdef (Ior) ior Ior #end
  #ifdef (Fade) fade_distance Fade fade_power 2 fade_color <0.2, 0.6, 0.9> #end
}

plane { y, 0 pigment { checker rgb 0.9, rgb 0.3 } finish { ambient 0.15 diffuse 0.7 }
  #ifdef (NoShadow) no_shadow #end
}
#declare K = 0;
#while (K < 9)
  sphere { <mod(K, 3) * 1.6 - 1.6, 0.6, div(K, 3) * 1.6 - 0.8>, 0.6
    texture { pigment { P } finish { F } } interior { I }
    #ifdef (NoShadow) no_shadow #end
  }
  #declare K = K + 1;
#end
