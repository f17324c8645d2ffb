% !x needs a value
{usereg !x} exec
% expect error: stackunderflow
