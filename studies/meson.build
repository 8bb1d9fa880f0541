install_data('aircraft/p11.ini', 'aircraft/p11-original.ini', install_dir: aircraft_install_dir)
