% a mark prints as -mark- with == and --nostringval-- with =
mark == mark =
% expect: -mark-
% expect: --nostringval--
