# For scripts/library-graph.sh (cmake --graphviz): the project's own targets only, one graph.
set(GRAPHVIZ_GRAPH_NAME "microrov libraries")
set(GRAPHVIZ_EXTERNAL_LIBS FALSE)
set(GRAPHVIZ_GENERATE_PER_TARGET FALSE)
set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)
