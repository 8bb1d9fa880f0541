# The figures' styles: one gnuplot file per figure, loaded by the apps'
# scripts after the variables they set (apps/common/plot.h: plot_style).
# A user restyles a figure by a copy in a directory of $JETPACK_PLOT_PATH.
plot_styles = files('fit-flight.gp', 'fit-trims.gp', 'lin-bode.gp', 'sim-history.gp', 'sweep-maps.gp')
install_data(plot_styles, install_dir: datadir / 'plots')
