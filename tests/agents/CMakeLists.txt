# tests of agents: added as the library lands.
