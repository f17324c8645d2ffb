% dictionaries print as -dict- with == and --nostringval-- with =
<< /a 1 >> == << >> =
% expect: -dict-
% expect: --nostringval--
