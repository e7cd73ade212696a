"""The pieces of the synthetic scene generator (``python -m converters.synthetic``): the roundabout's
geometry and SUMO network (:mod:`.geometry`), the Lanelet2 map derived from that network
(:mod:`.lanelets`) and the traffic simulated on it, written as INTERACTION recordings
(:mod:`.traffic`). :mod:`converters.synthetic` puts them together and holds the public names."""
