// Tests: string functions (strlen, substr, concat, str, val, asc, chr, strcmp, strupr, strlwr) computing sizes, positions and colours; #debug output.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.3, 3.1, -7.1> look_at <0, 0.6, 0> }
light_source { <-3.7, 6.3, -4.9> rgb 1 }
#declare Word = "Snell";
#declare Num = str(2.5, 0, 2);
#debug concat("word=", Word, " num=", Num, "\n")
#for (I, 1, strlen(Word))
  #declare Ch = substr(Word, I, 1);
  #declare K = asc(strlwr(Ch)) - asc("a");
  sphere { <(I - 3)*1.2, 0.3 + K/25, 0>, 0.3 + 0.02*K pigment { rgb <K/20, 1 - K/20, (strcmp(Ch, strupr(Ch)) = 0)> } }
#end
#declare Total = val(Num) + val(substr("x1.25", 2, 4));
sphere { <0, Total/2, 1.8>, 0.4 pigment { rgb <0.9, 0.9, (chr(65) = "A")*0.5> } }
plane { y, 0 pigment { rgb 0.7 } }
