#version 3.7;
global_settings { assumed_gamma 1 }
sphere { 0, 1 }
#for (I, 1, 2, 0.25) #debug concat(str(I,0,2), " ") #end
#debug concat(str(I,0,2), "\n")
#declare R = 0;
#switch (2) #case (1) #declare R = R + 1; #case (2) #declare R = R + 10; #case (3) #declare R = R + 100; #break #case (4) #declare R = R + 1000; #end
#debug concat(str(R,0,0), "\n")
#switch (5) #range (2, 4) #debug "low\n" #else #debug "else\n" #end
#macro Inc(V) #debug Inc(V) #debugre V = V + 1; #end
#declare A = 5; Inc(A) #declare B = 5; Inc(B+0nsion_size(Arr,2),0,0), " ", str(defined(Arr),0,0), str(defined(Nope),0,0), "\n")
#macro Sq(X) (X*X) #end
#debug concat(str(Sq(3)+1,0,0), "\n")
#local L = 7; #debug concat(str(L,0,0), "\n")
#declare K = 0; #while (1) #declare K = K + 1; #if (K > 4) #break #end #end
#debug concat(str(K,difference)
