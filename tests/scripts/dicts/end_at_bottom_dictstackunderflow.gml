% end with only the permanent dictionaries left
end
% expect error: dictstackunderflow in 'end'
