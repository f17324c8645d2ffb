% beginning dictionaries forever overflows the dictionary stack
{currentdict begin} loop
% expect error: dictstackoverflow in 'begin'
