% lattice.gml: one entry to the catalogue of lattices; -D lattice=NAME picks one (default octet,
% the paper's), each also a script of its own in this folder:
%   cubic bcc bccz fcc octet kelvin diamond rhombic foam graded_octet
%   gmlrun scripts/lattice.gml ARTEFACT -D lattice=kelvin [-D name=value ...] [-o DIR]
/lattice_scripts << /cubic "cubic.gml" /bcc "bcc.gml" /bccz "bccz.gml" /fcc "fcc.gml" /octet "octet_truss.gml"
  /kelvin "kelvin.gml" /diamond "diamond.gml" /rhombic "rhombic.gml" /foam "foam.gml" /graded_octet "graded_octet.gml" >> def
/lattice "octet" default
lattice_scripts lattice cvn known not {
  /lattice "lattice must be one of cubic, bcc, bccz, fcc, octet, kelvin, diamond, rhombic, foam or graded_octet" refuseparam
} if
lattice_scripts lattice cvn get run
