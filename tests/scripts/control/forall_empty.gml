% forall over empty collections never runs the body
[] {"no" =} forall "" {"no" =} forall 0 dict {"no" =} forall "done" =
% expect: done
