% Report helpers: fixed decimals, file stems, a clock.
3.14159 2 fixed == "scans/nefertiti.obj" pathstem == realtime type ==
% expect: "3.14"
% expect: "nefertiti"
% expect: integertype
