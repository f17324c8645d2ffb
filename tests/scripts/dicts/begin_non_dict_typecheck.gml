% begin needs a dictionary
5 begin
% expect error: typecheck in 'begin'
