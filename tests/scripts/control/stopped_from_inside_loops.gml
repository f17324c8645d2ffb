% an error deep inside loops unwinds them all to the stopped
{ 1 1 3 { 10 {pop} repeat } for } stopped = $error /errorname get = count =
% expect: true
% expect: stackunderflow
% expect: 0
