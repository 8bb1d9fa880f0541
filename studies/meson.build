install_data('aircraft/p11.ini', 'aircraft/p11-original.ini', 'aircraft/single-duct.ini',
             'aircraft/tandem.ini', 'aircraft/quad.ini', install_dir: aircraft_install_dir)
