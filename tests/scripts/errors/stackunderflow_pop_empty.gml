% pop of an empty stack
pop
% expect error: stackunderflow in 'pop'
% expect stderr: stackunderflow_pop_empty.gml:2:1: stackunderflow in 'pop'
