% insertion sort of an array in place, using registers
/isort {
  usereg !a
  1 1 :a length 1 sub {
    !i :a :i get !key :i 1 sub !j
    { :j 0 lt { exit } if :a :j get :key le { exit } if
      :a :j 1 add :a :j get put :j 1 sub !j } loop
    :a :j 1 add :key put
  } for
  :a
} def
[9 7 5 3 1 2 4 6 8 0] isort == [3.5 -1 2] isort ==
% expect: [0 1 2 3 4 5 6 7 8 9]
% expect: [-1 2 3.5]
