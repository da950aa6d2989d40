/* isdigit, toupper ...: the importer knows none of them; a keyboard callback never runs */
