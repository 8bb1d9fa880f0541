install_headers('jetpack.h', 'export.h', 'model.h', 'params.h', 'aircraft.h', 'duct.h', 'trim.h', 'linear.h', 'modes.h', 'envelope.h', 'derivatives.h', 'sweep.h', 'control.h', 'statefb.h', 'sim.h', 'identify.h', 'freq.h', 'hq.h', 'hq_criteria.h', 'lqr.h',
  subdir: 'jetpack')
