% //name of a name that is not defined yet is an undefined error when read
{//not_yet_defined}
% expect error: undefined
