% beginning dictionaries without end overflows the dictionary stack
{1 dict begin} loop
% expect error: dictstackoverflow in 'begin'
