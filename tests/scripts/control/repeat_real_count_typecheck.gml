% the repeat count must be an integer
2.0 {} repeat
% expect error: typecheck in 'repeat'
