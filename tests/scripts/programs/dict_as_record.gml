% dictionaries as records, with paths to read nested fields
/people [
  << /name "Ada" /born 1815 /place << /city "London" >> >>
  << /name "Alan" /born 1912 /place << /city "London" >> >>
  << /name "Grace" /born 1906 /place << /city "New York" >> >>
] def
people { dup .name print " " print dup .born 10 string cvs print " " print .place.city = } forall
0 people { .born add } forall people length idiv =
% expect: Ada 1815 London
% expect: Alan 1912 London
% expect: Grace 1906 New York
% expect: 1877
