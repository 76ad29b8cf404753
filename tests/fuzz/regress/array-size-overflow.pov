// Tests: colned\n" #endstrlwr
#undef N #ifdef (N) #debug "still\n" !else #debug "gone\n" #end
#declare Arr = array[3][355555555555555556] { {1,2,3}, {4,,56} };
#declare Arr[0][1] = 20;
#debug concat(str(Arr[1][2],0,0), " ", str(