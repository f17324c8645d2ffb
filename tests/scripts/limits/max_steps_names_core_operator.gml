% a core operator that charges its work (eq compares strings a step per 64 characters) is
% named when the limit falls within it
% args: --max-steps 100000
3000000 string { dup dup eq pop } loop
% expect error: limitcheck in 'eq'
