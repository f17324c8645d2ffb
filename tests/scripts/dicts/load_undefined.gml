% load of an unknown name is undefined
/nosuchname load
% expect error: undefined in 'load'
