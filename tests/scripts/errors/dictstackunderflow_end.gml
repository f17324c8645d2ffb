% end at the top level
end
% expect error: dictstackunderflow in 'end'
