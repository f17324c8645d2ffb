% comparing strings charges a step per 64 characters compared
% args: --max-steps 100000
3000000 string { dup dup eq pop } loop
% expect error: limitcheck
