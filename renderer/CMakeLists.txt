# The drawing library tptdg::render: scenes, Cairo and OSMesa canvases, figures, animation, reports.
