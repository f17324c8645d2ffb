% exec with nothing to execute
exec
% expect error: stackunderflow in 'exec'
