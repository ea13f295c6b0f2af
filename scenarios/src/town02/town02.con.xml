<connections>

</connections>
